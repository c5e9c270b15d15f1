# The Python module: capsflow/ (pure Python) + the pybind11 extension capsflow._capsflow, laid out
# in ${CMAKE_CURRENT_BINARY_DIR} as an importable package: PYTHONPATH=<build>/python.
pybind11_add_module(capsflow_python MODULE NO_EXTRAS
  module.cpp
  numpy_arrays.cpp
  mesh_binding.cpp
  stokes_binding.cpp
  membrane_binding.cpp
  model_binding.cpp
  simulation_binding.cpp
  analysis_binding.cpp
  theory_binding.cpp)
target_link_libraries(capsflow_python PRIVATE capsflow_options capsflow_run capsflow_analysis capsflow_theory)
set_target_properties(capsflow_python PROPERTIES
  OUTPUT_NAME _capsflow
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/capsflow)

set(CAPSFLOW_PYTHON_SOURCES capsflow/__init__.py capsflow/prolongation.py capsflow/rest_states.py)
foreach(file IN LISTS CAPSFLOW_PYTHON_SOURCES)
  add_custom_command(OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/${file}
    COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_SOURCE_DIR}/${file} ${CMAKE_CURRENT_BINARY_DIR}/${file}
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${file})
  list(APPEND CAPSFLOW_PYTHON_COPIES ${CMAKE_CURRENT_BINARY_DIR}/${file})
endforeach()
add_custom_target(capsflow_python_package ALL DEPENDS ${CAPSFLOW_PYTHON_COPIES})
add_dependencies(capsflow_python capsflow_python_package)

# `cmake --install`: the package into Python's site-packages layout under the prefix
# (CMAKE_INSTALL_PREFIX/lib/python3/dist-packages unless CAPSFLOW_PYTHON_INSTALL_DIR is set).
set(CAPSFLOW_PYTHON_INSTALL_DIR "lib/python3/dist-packages" CACHE STRING "Install folder of the capsflow package")
install(TARGETS capsflow_python LIBRARY DESTINATION ${CAPSFLOW_PYTHON_INSTALL_DIR}/capsflow)
install(FILES ${CAPSFLOW_PYTHON_SOURCES} DESTINATION ${CAPSFLOW_PYTHON_INSTALL_DIR}/capsflow)
