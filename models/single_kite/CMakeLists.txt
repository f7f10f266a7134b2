kitewake_add_plugin(single_kite SOURCES single_kite.cpp)
target_include_directories(single_kite PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
