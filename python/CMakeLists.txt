# The Python module `brash` (docs/python.md): the package python/brash/ and its extension _brash
# (pybind11, Debian's pybind11-dev) over brash_app. Built into build/python/brash/ (PYTHONPATH=build/python)
# and installed into Debian's dist-packages.
pybind11_add_module(_brash MODULE src/brash_module.cpp)
target_link_libraries(_brash PRIVATE brash_app)
brash_target_defaults(_brash)
set(BRASH_PYTHON_DIR ${CMAKE_BINARY_DIR}/python/brash)
set_target_properties(_brash PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${BRASH_PYTHON_DIR})
add_custom_command(TARGET _brash POST_BUILD
  COMMAND ${CMAKE_COMMAND} -E copy_if_different ${CMAKE_CURRENT_SOURCE_DIR}/brash/__init__.py
          ${BRASH_PYTHON_DIR}/__init__.py)
set(BRASH_PYTHON_INSTALL_DIR lib/python3/dist-packages/brash CACHE STRING "where `import brash` is installed")
install(TARGETS _brash LIBRARY DESTINATION ${BRASH_PYTHON_INSTALL_DIR})
install(FILES brash/__init__.py DESTINATION ${BRASH_PYTHON_INSTALL_DIR})
