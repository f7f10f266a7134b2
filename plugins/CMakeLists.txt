# Wake and convection plugins, one folder per family.
add_subdirectory(convection)
add_subdirectory(vortex_wake)
add_subdirectory(steady_wake)
