# kitewake_add_plugin(<target> SOURCES <src>... [LIBRARIES <lib>...]
#                     [OUTPUT_DIRECTORY <dir>] [NO_INSTALL])
#
# Builds a kitewake plugin: a MODULE library named kitewake_<target>.so that
# links the plugin SDK (never the engine), hides every symbol but its entry point and is installed
# into the plugin directory of the kitewake it was built against
# (<kitewake prefix>/lib/kitewake/plugins, which the installed CLI searches;
# set KITEWAKE_PLUGIN_INSTALL_DIR before the call to install elsewhere).
# Without a build type (single-configuration generators) the plugin is
# compiled optimized anyway (-O3 -DNDEBUG): a plugin built unoptimized makes
# `optimize` an order of magnitude slower.
# Used in-tree and, through find_package(kitewake), by out-of-tree plugins.
function(kitewake_add_plugin target)
  cmake_parse_arguments(KWP "NO_INSTALL" "OUTPUT_DIRECTORY" "SOURCES;LIBRARIES" ${ARGN})
  if(NOT KWP_SOURCES)
    message(FATAL_ERROR "kitewake_add_plugin(${target}): SOURCES is required")
  endif()
  add_library(${target} MODULE ${KWP_SOURCES})
  target_link_libraries(${target} PRIVATE kitewake::sdk ${KWP_LIBRARIES})
  if(TARGET kitewake_warnings)
    target_link_libraries(${target} PRIVATE kitewake_warnings)
  endif()
  target_compile_features(${target} PRIVATE cxx_std_20)
  get_property(_multi GLOBAL PROPERTY GENERATOR_IS_MULTI_CONFIG)
  if(NOT _multi AND NOT CMAKE_BUILD_TYPE)
    target_compile_options(${target} PRIVATE -O3 -DNDEBUG)
    if(NOT KITEWAKE_SAID_OPTIMIZED)
      message(STATUS "kitewake: no CMAKE_BUILD_TYPE; plugins are built optimized (-O3 -DNDEBUG)")
      set(KITEWAKE_SAID_OPTIMIZED ON PARENT_SCOPE)
    endif()
  endif()
  set_target_properties(${target} PROPERTIES
    PREFIX ""
    OUTPUT_NAME "kitewake_${target}"
    CXX_VISIBILITY_PRESET hidden
    VISIBILITY_INLINES_HIDDEN ON
    POSITION_INDEPENDENT_CODE ON)
  if(KWP_OUTPUT_DIRECTORY)
    set_target_properties(${target} PROPERTIES LIBRARY_OUTPUT_DIRECTORY "${KWP_OUTPUT_DIRECTORY}")
  elseif(DEFINED KITEWAKE_PLUGIN_OUTPUT_DIRECTORY)
    set_target_properties(${target} PROPERTIES LIBRARY_OUTPUT_DIRECTORY "${KITEWAKE_PLUGIN_OUTPUT_DIRECTORY}")
  endif()
  if(NOT KWP_NO_INSTALL)
    if(DEFINED KITEWAKE_PLUGIN_INSTALL_DIR)
      set(_dest "${KITEWAKE_PLUGIN_INSTALL_DIR}")
    else()
      include(GNUInstallDirs)
      set(_dest "${CMAKE_INSTALL_LIBDIR}/kitewake/plugins")
    endif()
    install(TARGETS ${target} LIBRARY DESTINATION "${_dest}")
  endif()
endfunction()
