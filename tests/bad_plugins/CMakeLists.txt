# Deliberately broken plugins, each in a directory of its own so a test can
# point the loader at exactly one of them.
set(KITEWAKE_BAD_PLUGIN_DIR ${PROJECT_BINARY_DIR}/tests/bad_plugins PARENT_SCOPE)
set(_dir ${PROJECT_BINARY_DIR}/tests/bad_plugins)

foreach(bad abi_mismatch bad_magic eigen_align_mismatch duplicate_name throwing_constructor wrong_derivative
    dropped_core_derivative string_abi_mismatch layout_mismatch ignores_carried_setting ignores_speed_ratio
    age_in_seconds undeclared_age)
  kitewake_add_plugin(bad_${bad} SOURCES ${bad}.cpp OUTPUT_DIRECTORY ${_dir}/${bad} NO_INSTALL)
  list(APPEND KITEWAKE_BAD_PLUGINS bad_${bad})
endforeach()
target_compile_definitions(bad_eigen_align_mismatch PRIVATE EIGEN_MAX_ALIGN_BYTES=0)
target_compile_definitions(bad_string_abi_mismatch PRIVATE _GLIBCXX_USE_CXX11_ABI=0)

# Not a plugin: a shared library without the entry symbol, but with the name.
add_library(bad_not_a_plugin MODULE not_a_plugin.cpp)
set_target_properties(bad_not_a_plugin PROPERTIES PREFIX "" OUTPUT_NAME kitewake_not_a_plugin
  LIBRARY_OUTPUT_DIRECTORY ${_dir}/not_a_plugin)
list(APPEND KITEWAKE_BAD_PLUGINS bad_not_a_plugin)

# Not even a shared object: a text file with a plugin's name.
file(MAKE_DIRECTORY ${_dir}/not_elf)
file(WRITE ${_dir}/not_elf/kitewake_not_elf.so "this is a text file, not a shared library\n")

set(KITEWAKE_BAD_PLUGINS ${KITEWAKE_BAD_PLUGINS} PARENT_SCOPE)
