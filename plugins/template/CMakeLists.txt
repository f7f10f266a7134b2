# A starter template for a kitewake plugin built out of tree. Copy this folder,
# rename the target and the class, and build against an installed kitewake:
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=/path/to/kitewake/prefix
#   cmake --build build
#   kitewake --plugin-path build describe smoothed_dipole
#   kitewake-conformance --plugin-path build --plugin smoothed_dipole
cmake_minimum_required(VERSION 3.25)
project(kitewake_smoothed_dipole LANGUAGES CXX)

find_package(kitewake 0.1 REQUIRED)

kitewake_add_plugin(smoothed_dipole SOURCES smoothed_dipole.cpp)
