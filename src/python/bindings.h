#pragma once
// The parts of the `ccbn` Python module, each adding its functions and
// classes; none holds logic of its own (they call the core as the command
// line does).
#include <pybind11/pybind11.h>

namespace ccbn::python {

void bind_errors(pybind11::module_& m);    ///< core exceptions as Python ones
void bind_mesh(pybind11::module_& m);      ///< Mesh, load_mesh, density
void bind_sample(pybind11::module_& m);    ///< Sample, sample
void bind_measures(pybind11::module_& m);  ///< rpd, analyze
void bind_remesh(pybind11::module_& m);    ///< Remesh, remesh

}  // namespace ccbn::python
