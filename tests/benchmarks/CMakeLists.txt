# One Google Benchmark suite, `kitewake_benchmarks` (built with the project so
# it cannot rot; run by hand, not by ctest): AD scalars, wake-element kernels,
# the kite DAE, simulation (a period with wake, a DAE step), and the OCP's
# NLP evaluations and whole Ipopt iterations, and one factorization of its KKT
# system by MUMPS, dense and banded. Select with
# --benchmark_filter=REGEX; figures go to docs/performance.md.
find_package(benchmark REQUIRED)
add_executable(kitewake_benchmarks
  ad_scalar_benchmark.cpp wake_element_benchmark.cpp dynamics_benchmark.cpp simulation_benchmark.cpp
  ocp_cases.cpp nlp_benchmark.cpp kkt_benchmark.cpp)
# The KKT benchmark calls MUMPS (sequential, as Debian's Ipopt does) and LAPACK.
find_package(LAPACK REQUIRED)
find_library(DMUMPS_SEQ dmumps_seq REQUIRED)
find_path(MUMPS_SEQ_MPI_INCLUDE mpi.h PATHS /usr/include/mumps_seq NO_DEFAULT_PATH REQUIRED)
target_link_libraries(kitewake_benchmarks PRIVATE kitewake::framework benchmark::benchmark benchmark::benchmark_main
  ${DMUMPS_SEQ} LAPACK::LAPACK)
target_include_directories(kitewake_benchmarks PRIVATE ${MUMPS_SEQ_MPI_INCLUDE})
target_include_directories(kitewake_benchmarks PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../support)
# The plugins it loads at run time.
add_dependencies(kitewake_benchmarks dual_kite single_kite vortex_wake convection)
# `cmake --build build --target benchmarks` builds it; tests/benchmarks/run_all.sh runs it.
add_custom_target(benchmarks)
add_dependencies(benchmarks kitewake_benchmarks)
# A stand-in for MUMPS' C entry point that counts and times Ipopt's
# analyses, factorizations and solves; whole_runs.sh preloads it.
add_library(mumps_call_counter MODULE mumps_call_counter.cpp)
target_link_libraries(mumps_call_counter PRIVATE ${CMAKE_DL_LIBS})
set_target_properties(mumps_call_counter PROPERTIES PREFIX "" LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib)
add_dependencies(benchmarks mumps_call_counter)
