# A starter template for a kitewake plugin built out of tree, installed with
# kitewake into <prefix>/share/kitewake/template. Copy this folder, rename the
# target and the class, and build against the installed kitewake:
#   cmake -S my_plugin -B build-plugin -DCMAKE_PREFIX_PATH=<kitewake prefix>
#   cmake --build build-plugin
#   ctest --test-dir build-plugin            # the plugin's own test and the conformance kit
#   cmake --install build-plugin             # into <kitewake prefix>/lib/kitewake/plugins
cmake_minimum_required(VERSION 3.25)
project(kitewake_smoothed_dipole LANGUAGES CXX)

find_package(kitewake 0.1 REQUIRED)

kitewake_add_plugin(smoothed_dipole SOURCES smoothed_dipole.cpp)

enable_testing()
# The plugin's physics, with non-default parameters, through the registry.
add_executable(smoothed_dipole_test smoothed_dipole_test.cpp)
target_link_libraries(smoothed_dipole_test PRIVATE kitewake::framework GTest::gtest)
target_compile_features(smoothed_dipole_test PRIVATE cxx_std_20)
add_dependencies(smoothed_dipole_test smoothed_dipole)
add_test(NAME smoothed_dipole.physics COMMAND smoothed_dipole_test $<TARGET_FILE_DIR:smoothed_dipole>)
# The conformance kit over this plugin alone.
add_test(NAME smoothed_dipole.conformance
  COMMAND ${KITEWAKE_CONFORMANCE_EXECUTABLE} --plugin-path $<TARGET_FILE_DIR:smoothed_dipole> --only-plugin-path
          --plugin smoothed_dipole --gtest_brief=1)
