# The conformance kit: a static library with the checks and the
# `kitewake-conformance` runner, both installed for out-of-tree plugins.
find_package(GTest CONFIG REQUIRED)

add_library(kitewake_conformance STATIC
  conformance.cpp
  convection_checks.cpp
  dynamics_checks.cpp
  solver_checks.cpp
  wake_checks.cpp)
add_library(kitewake::conformance ALIAS kitewake_conformance)
set_target_properties(kitewake_conformance PROPERTIES EXPORT_NAME conformance)
target_link_libraries(kitewake_conformance PUBLIC kitewake::framework GTest::gtest
)
target_compile_options(kitewake_conformance PRIVATE -Wall -Wextra -Wpedantic)

add_executable(kitewake-conformance conformance_main.cpp)
target_link_libraries(kitewake-conformance PRIVATE kitewake::conformance kitewake_warnings)

install(TARGETS kitewake_conformance EXPORT kitewakeTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(TARGETS kitewake-conformance RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
