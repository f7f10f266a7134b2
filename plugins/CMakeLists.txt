# Wake and convection plugins, one folder per family.
add_subdirectory(convection)
add_subdirectory(vortex_wake)
add_subdirectory(steady_wake)

# The starter template for plugins built out of tree (docs/writing-a-plugin.md
# builds it from here), installed as sources: not built as part of kitewake
# (tests/example_plugins builds its plugin in-tree so the suite checks it).
install(FILES template/CMakeLists.txt template/smoothed_dipole.cpp template/smoothed_dipole_test.cpp
  DESTINATION ${CMAKE_INSTALL_DATADIR}/kitewake/template)
