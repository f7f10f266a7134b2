# libFuzzer targets (KITEWAKE_FUZZ=ON, clang): one executable per input the
# program reads. tests/fuzz/run.sh builds the seed corpora from the shipped
# models and test configurations and runs each target for a bounded time.
function(kitewake_fuzz_target name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE kitewake::framework)
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  target_compile_definitions(${name} PRIVATE KITEWAKE_FUZZ_MODELS_DIR="${PROJECT_SOURCE_DIR}/models"
    KITEWAKE_FUZZ_CONFIGS_DIR="${PROJECT_SOURCE_DIR}/tests/integration/configs")
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/framework/src)
  # The plugins it loads at run time.
  add_dependencies(${name} dual_kite single_kite vortex_wake steady_wake convection ipopt nlopt)
endfunction()

kitewake_fuzz_target(fuzz_scenario fuzz_scenario.cpp)
kitewake_fuzz_target(fuzz_sweep fuzz_sweep.cpp)
kitewake_fuzz_target(fuzz_csv fuzz_csv.cpp)
kitewake_fuzz_target(fuzz_solution fuzz_solution.cpp)

# The plugin handshake: a real plugin's copy to corrupt (the convection
# plugin again, without coverage counters: the target loads and unloads it
# at every input, and libFuzzer keeps the counters of every library it saw)
# and a plugin whose handshake the target writes.
kitewake_add_plugin(fuzz_image_convection SOURCES ${PROJECT_SOURCE_DIR}/plugins/convection/register.cpp
  OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/plugin_image NO_INSTALL)
target_compile_options(fuzz_image_convection PRIVATE -fno-sanitize=fuzzer-no-link)
kitewake_add_plugin(fuzz_handshake SOURCES handshake_plugin.cpp
  OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/handshake_plugin NO_INSTALL)
kitewake_fuzz_target(fuzz_plugin fuzz_plugin.cpp)
add_dependencies(fuzz_plugin fuzz_image_convection fuzz_handshake)
target_compile_definitions(fuzz_plugin PRIVATE
  KITEWAKE_FUZZ_PLUGIN_IMAGE="$<TARGET_FILE:fuzz_image_convection>"
  KITEWAKE_FUZZ_HANDSHAKE_PLUGIN="$<TARGET_FILE:fuzz_handshake>")

# The Python module's dict scenario: an embedded interpreter imports the
# module this tree builds (KITEWAKE_PYTHON=ON).
if(TARGET kitewake_python)
  kitewake_fuzz_target(fuzz_python_dict fuzz_python_dict.cpp)
  target_link_libraries(fuzz_python_dict PRIVATE pybind11::embed)
  add_dependencies(fuzz_python_dict kitewake_python)
  target_compile_definitions(fuzz_python_dict PRIVATE KITEWAKE_FUZZ_PYTHON_DIR="${PROJECT_BINARY_DIR}/python")
endif()
