# Google Benchmark suites (built with the project so they cannot rot; run by
# hand, not by ctest). Figures go to docs/performance.md.
find_package(benchmark REQUIRED)
add_executable(ad_scalar_benchmark ad_scalar_benchmark.cpp)
target_link_libraries(ad_scalar_benchmark PRIVATE kitewake::framework benchmark::benchmark)
add_executable(wake_element_benchmark wake_element_benchmark.cpp)
target_link_libraries(wake_element_benchmark PRIVATE kitewake::framework benchmark::benchmark)
add_executable(dynamics_benchmark dynamics_benchmark.cpp)
target_link_libraries(dynamics_benchmark PRIVATE kitewake::framework benchmark::benchmark)
add_dependencies(dynamics_benchmark dual_kite)
add_executable(simulation_benchmark simulation_benchmark.cpp)
target_link_libraries(simulation_benchmark PRIVATE kitewake::framework benchmark::benchmark)
add_dependencies(simulation_benchmark single_kite vortex_wake convection)
add_executable(nlp_benchmark nlp_benchmark.cpp)
target_link_libraries(nlp_benchmark PRIVATE kitewake::framework benchmark::benchmark)
add_dependencies(nlp_benchmark dual_kite vortex_wake convection)
# `cmake --build build --target benchmarks` builds every suite;
# tests/benchmarks/run_all.sh build runs them all.
add_custom_target(benchmarks)
add_dependencies(benchmarks ad_scalar_benchmark wake_element_benchmark dynamics_benchmark
  simulation_benchmark nlp_benchmark)
foreach(b ad_scalar_benchmark wake_element_benchmark dynamics_benchmark simulation_benchmark nlp_benchmark)
  target_include_directories(${b} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../support)
endforeach()
