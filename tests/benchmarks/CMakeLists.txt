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
