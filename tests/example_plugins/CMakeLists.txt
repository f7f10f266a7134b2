# Test-only example plugins, in a directory the CLI does not search by
# default: `kitewake plugins` lists only real plugins.
set(_dir ${PROJECT_BINARY_DIR}/tests/example_plugins)
set(KITEWAKE_EXAMPLE_PLUGIN_DIR ${_dir} PARENT_SCOPE)
kitewake_add_plugin(test_tethered_mass SOURCES tethered_mass.cpp OUTPUT_DIRECTORY ${_dir} NO_INSTALL)
kitewake_add_plugin(test_straight_wing SOURCES straight_wing.cpp OUTPUT_DIRECTORY ${_dir} NO_INSTALL)
# The out-of-tree starter template, also built in-tree so its checks run here.
kitewake_add_plugin(smoothed_dipole SOURCES ${PROJECT_SOURCE_DIR}/plugins/template/smoothed_dipole.cpp
  OUTPUT_DIRECTORY ${_dir} NO_INSTALL)
set(KITEWAKE_EXAMPLE_PLUGINS test_tethered_mass test_straight_wing smoothed_dipole PARENT_SCOPE)
