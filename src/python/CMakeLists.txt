# The `ccbn` Python module (pybind11, numpy), built when Debian's
# pybind11-dev and python3-dev are present: importable from build/python,
# installed into CCBN_PYTHON_INSTALL_DIR by cmake --install.
pybind11_add_module(ccbn_python NO_EXTRAS
  error_bindings.cpp
  measure_bindings.cpp
  mesh_bindings.cpp
  module.cpp
  numpy_arrays.cpp
  remesh_bindings.cpp
  sample_bindings.cpp)
set_target_properties(ccbn_python PROPERTIES OUTPUT_NAME ccbn LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/python)
target_link_libraries(ccbn_python PRIVATE ccbn_core TBB::tbb)
target_compile_definitions(ccbn_python PRIVATE CCBN_VERSION="${PROJECT_VERSION}")
ccbn_warnings(ccbn_python)

# lib/python3.X/dist-packages: on Debian's python3 path under /usr/local
# (the default prefix) and under /usr alike.
set(CCBN_PYTHON_INSTALL_DIR "lib/python${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}/dist-packages" CACHE STRING
    "Where cmake --install puts the ccbn Python module (relative to the prefix)")
install(TARGETS ccbn_python LIBRARY DESTINATION ${CCBN_PYTHON_INSTALL_DIR})
