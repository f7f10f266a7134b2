cmake_minimum_required(VERSION 3.25)
project(kitewake VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Wake-aware simulation and optimal control of crosswind kites")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
# Plugins export one entry symbol; everything else stays hidden (DESIGN: plugin ABI).
set(CMAKE_CXX_VISIBILITY_PRESET hidden)
set(CMAKE_VISIBILITY_INLINES_HIDDEN ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(KITEWAKE_BUILD_TESTS "Build the test suite" ON)
option(KITEWAKE_WERROR "Treat warnings as errors" OFF)
option(KITEWAKE_SANITIZE "Build everything with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
if(KITEWAKE_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
# ThreadSanitizer (tests/sanitizers/threads.sh: the Python module's solves in
# threads); not with KITEWAKE_SANITIZE, which it excludes.
option(KITEWAKE_SANITIZE_THREADS "Build everything with ThreadSanitizer" OFF)
if(KITEWAKE_SANITIZE_THREADS)
  if(KITEWAKE_SANITIZE)
    message(FATAL_ERROR "KITEWAKE_SANITIZE_THREADS and KITEWAKE_SANITIZE exclude each other (one sanitizer runtime per process)")
  endif()
  add_compile_options(-fsanitize=thread)
  add_link_options(-fsanitize=thread)
endif()
# Coverage-guided fuzz targets (tests/fuzz, libFuzzer): clang only; every
# library and plugin is instrumented, so a fuzzed input's path through a
# plugin counts too. Build in a tree of its own (docs/fuzzing.md).
option(KITEWAKE_FUZZ "Build the libFuzzer targets of tests/fuzz (needs clang)" OFF)
if(KITEWAKE_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "KITEWAKE_FUZZ needs clang (libFuzzer): CC=clang CXX=clang++ cmake ... -DKITEWAKE_FUZZ=ON")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

include(GNUInstallDirs)
# Build tree mirrors the install tree: bin/, lib/, lib/kitewake/plugins/. The
# loader looks for plugins next to the framework library, which is the build
# tree when run from it and the install prefix when installed.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/${CMAKE_INSTALL_BINDIR})
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR})
set(KITEWAKE_PLUGIN_SUBDIR ${CMAKE_INSTALL_LIBDIR}/kitewake/plugins)
set(CMAKE_INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
set(KITEWAKE_PLUGIN_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/${KITEWAKE_PLUGIN_SUBDIR})
set(KITEWAKE_PLUGIN_INSTALL_DIR ${KITEWAKE_PLUGIN_SUBDIR})

add_library(kitewake_warnings INTERFACE)
target_compile_options(kitewake_warnings INTERFACE -Wall -Wextra -Wpedantic
  $<$<BOOL:${KITEWAKE_WERROR}>:-Werror>)

find_package(PkgConfig REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(fmt REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(Boost 1.74 REQUIRED)
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)
pkg_check_modules(NLOPT REQUIRED IMPORTED_TARGET nlopt)
# SuiteSparse's UMFPACK (Debian's libsuitesparse-dev: no CMake or pkg-config
# files in this version): the KKT factorization of the post-optimal sensitivities.
find_path(UMFPACK_INCLUDE_DIR umfpack.h PATH_SUFFIXES suitesparse REQUIRED)
find_library(UMFPACK_LIBRARY umfpack REQUIRED)
add_library(SuiteSparse::UMFPACK UNKNOWN IMPORTED)
set_target_properties(SuiteSparse::UMFPACK PROPERTIES IMPORTED_LOCATION ${UMFPACK_LIBRARY}
  INTERFACE_INCLUDE_DIRECTORIES ${UMFPACK_INCLUDE_DIR})

# MPI for `kitewake sweep` across ranks (OpenMPI from Debian); optional: on
# when found, off with -DKITEWAKE_MPI=OFF. Without it a sweep uses local
# worker processes and refuses to run under mpirun.
find_package(MPI COMPONENTS CXX)
option(KITEWAKE_MPI "Build kitewake sweep's MPI scheduler" ${MPI_CXX_FOUND})
if(KITEWAKE_MPI AND NOT MPI_CXX_FOUND)
  message(FATAL_ERROR "KITEWAKE_MPI is on but no MPI was found (install libopenmpi-dev)")
endif()
message(STATUS "kitewake sweep over MPI: ${KITEWAKE_MPI}")

# `import kitewake` (pybind11 from Debian), for Debian's own python3 when it
# is there (a pyenv or conda python3 first on PATH has neither its NumPy nor
# its pytest): -DPython3_EXECUTABLE=... chooses another.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 COMPONENTS Interpreter Development)
find_package(pybind11 2.6 CONFIG QUIET)
option(KITEWAKE_PYTHON "Build the Python module (import kitewake)" ${pybind11_FOUND})
message(STATUS "kitewake Python module: ${KITEWAKE_PYTHON}")

include(framework/cmake/KitewakePlugin.cmake)

add_subdirectory(framework)
add_subdirectory(plugins)
add_subdirectory(models)
add_subdirectory(solvers)
if(KITEWAKE_PYTHON)
  add_subdirectory(python)
endif()
if(KITEWAKE_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(KITEWAKE_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
