# `import kitewake`: the framework from Python (pybind11, NumPy arrays out).
# Built into build/python (PYTHONPATH=build/python), installed into the
# prefix's Python path by `cmake --install`.
pybind11_add_module(kitewake_python module.cpp module_support.cpp errors.cpp scenarios.cpp dict_as_json.cpp commands.cpp
  element_wake.cpp dynamics.cpp)
set_target_properties(kitewake_python PROPERTIES OUTPUT_NAME kitewake
  LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python
  # The framework library next to the module's install, and in the build tree.
  INSTALL_RPATH "$ORIGIN/../..:${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_LIBDIR}"
  BUILD_RPATH "${PROJECT_BINARY_DIR}/lib")
target_link_libraries(kitewake_python PRIVATE kitewake_framework fmt::fmt kitewake_warnings)
set(KITEWAKE_PYTHON_INSTALL_DIR "${CMAKE_INSTALL_LIBDIR}/python3/dist-packages" CACHE STRING
  "Where `cmake --install` puts the Python module (relative to the prefix)")
install(TARGETS kitewake_python LIBRARY DESTINATION ${KITEWAKE_PYTHON_INSTALL_DIR})
