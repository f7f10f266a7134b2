kitewake_add_plugin(convection SOURCES register.cpp)
