# The plugin SDK (libkitewake_sdk.so), the engine (libkitewake.so) and the
# `kitewake` CLI.

configure_file(include/kitewake/version.hpp.in
               ${PROJECT_BINARY_DIR}/generated/include/kitewake/version.hpp @ONLY)

# The plugin SDK (libkitewake_sdk.so): what a plugin links and nothing more:
# the scalar types and errors (core), the interfaces, the shared kernels and
# numerics, parameter specs and values. The engine below (loader, config,
# simulation, OCP, commands) links it; a plugin never links the engine.
add_library(kitewake_sdk SHARED
  src/core/anchors.cpp
  src/core/atomic_file.cpp
  src/core/text.cpp
  src/interfaces/plugin_failure.cpp
  src/kernels/trevisi_lifting_line.cpp
  src/numerics/adaptive_quadrature.cpp
  src/numerics/periodic_spline.cpp
  src/params/parameter_spec.cpp
  src/params/value.cpp)
add_library(kitewake::sdk ALIAS kitewake_sdk)
set_target_properties(kitewake_sdk PROPERTIES
  OUTPUT_NAME kitewake_sdk
  VERSION ${PROJECT_VERSION}
  SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR}
  EXPORT_NAME sdk)
target_include_directories(kitewake_sdk PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/generated/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(kitewake_sdk PUBLIC cxx_std_20)
# Boost 1.74's Boost.DLL otherwise needs boost_filesystem (DESIGN: toolchain facts).
target_compile_definitions(kitewake_sdk PUBLIC BOOST_DLL_USE_STD_FS)
target_link_libraries(kitewake_sdk
  PUBLIC Eigen3::Eigen Boost::headers
  PRIVATE fmt::fmt kitewake_warnings)

# The engine (libkitewake.so): the plugin loader and registry, strict YAML
# config, simulation, optimal control and the commands.
add_library(kitewake_framework SHARED
  src/commands/command_table.cpp
  src/commands/optimize/figures.cpp
  src/commands/optimize/homotopy_schedule.cpp
  src/commands/optimize/optimize.cpp
  src/commands/optimize/outputs.cpp
  src/commands/optimize/replay.cpp
  src/commands/optimize/momentum_balance.cpp
  src/commands/optimize/sensitivities.cpp
  src/commands/optimize/flat_directions.cpp
  src/commands/optimize/warm_start.cpp
  src/commands/probe/probe.cpp
  src/commands/run_summary.cpp
  src/commands/scenario_components.cpp
  src/commands/simulate/marching.cpp
  src/commands/simulate/results.cpp
  src/commands/simulate/settings.cpp
  src/commands/simulate/simulate.cpp
  src/commands/simulate/wake_series.cpp
  src/commands/steady/steady.cpp
  src/commands/sweep/case.cpp
  src/commands/sweep/local.cpp
  src/commands/sweep/mpi.cpp
  src/commands/sweep/plan.cpp
  src/commands/sweep/sweep.cpp
  src/commands/sweep/tables.cpp
  src/config/scenario.cpp
  src/config/scenario_schema.cpp
  src/config/scenario_yaml.cpp
  src/config/yaml_config.cpp
  src/config/yaml_convert.cpp
  src/config/yaml_validator.cpp
  src/io/csv.cpp
  src/io/input_file.cpp
  src/io/plot.cpp
  src/io/vtk.cpp
  src/ocp/block_nlp.cpp
  src/ocp/nlp_sensitivity.cpp
  src/ocp/periodic_ocp.cpp
  src/ocp/periodic_ocp_point.cpp
  src/ocp/periodic_ocp_steady_wake.cpp
  src/ocp/periodic_ocp_wake.cpp
  src/ocp/radau.cpp
  src/plugin/describe.cpp
  src/plugin/elf_image_check.cpp
  src/plugin/registry.cpp
  src/sim/dae_integrator.cpp
  src/sim/periodic_wake.cpp
  src/sim/steady_orbit_wake.cpp
  src/sim/prescribed_trajectory.cpp
  src/sim/wake_marcher.cpp)
add_library(kitewake::framework ALIAS kitewake_framework)
set_target_properties(kitewake_framework PROPERTIES
  OUTPUT_NAME kitewake
  VERSION ${PROJECT_VERSION}
  SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR}
  EXPORT_NAME framework)

# OpenMP: the NLP assembler evaluates its blocks' derivatives in parallel.
find_package(OpenMP REQUIRED COMPONENTS CXX)
target_link_libraries(kitewake_framework
  PUBLIC kitewake::sdk
  PRIVATE yaml-cpp fmt::fmt nlohmann_json::nlohmann_json OpenMP::OpenMP_CXX SuiteSparse::UMFPACK ${CMAKE_DL_LIBS}
          kitewake_warnings)
if(KITEWAKE_MPI)
  target_link_libraries(kitewake_framework PRIVATE MPI::MPI_CXX)
  set_source_files_properties(src/commands/sweep/mpi.cpp PROPERTIES COMPILE_DEFINITIONS KITEWAKE_WITH_MPI=1)
endif()

add_executable(kitewake
  cli/main.cpp
  cli/plugin_commands.cpp
  cli/run_commands.cpp)
target_link_libraries(kitewake PRIVATE kitewake::framework CLI11::CLI11 fmt::fmt kitewake_warnings)

add_subdirectory(testing)

# ---- install: CLI, library, headers, conformance kit, CMake package ----
include(CMakePackageConfigHelpers)
install(TARGETS kitewake_sdk kitewake_framework EXPORT kitewakeTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS kitewake RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY include/kitewake DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
  FILES_MATCHING PATTERN "*.hpp")
install(FILES ${PROJECT_BINARY_DIR}/generated/include/kitewake/version.hpp
  DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/kitewake)
set(KITEWAKE_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/kitewake)
install(EXPORT kitewakeTargets NAMESPACE kitewake:: DESTINATION ${KITEWAKE_CMAKE_DIR})
configure_package_config_file(cmake/kitewakeConfig.cmake.in
  ${PROJECT_BINARY_DIR}/kitewakeConfig.cmake
  INSTALL_DESTINATION ${KITEWAKE_CMAKE_DIR}
  PATH_VARS CMAKE_INSTALL_BINDIR KITEWAKE_PLUGIN_SUBDIR)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/kitewakeConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES
  ${PROJECT_BINARY_DIR}/kitewakeConfig.cmake
  ${PROJECT_BINARY_DIR}/kitewakeConfigVersion.cmake
  cmake/KitewakePlugin.cmake
  DESTINATION ${KITEWAKE_CMAKE_DIR})
