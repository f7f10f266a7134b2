kitewake_add_plugin(vortex_wake SOURCES register.cpp)
