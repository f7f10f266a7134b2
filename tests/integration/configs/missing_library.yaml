plugin_libraries: [kitewake_nothing.so]
