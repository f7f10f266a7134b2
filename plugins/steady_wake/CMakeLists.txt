kitewake_add_plugin(steady_wake SOURCES register.cpp)
