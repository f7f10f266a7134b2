kitewake_add_plugin(dual_kite SOURCES dual_kite.cpp)
target_include_directories(dual_kite PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
