// The `ccbn` Python module: capacity-constrained blue-noise sampling on
// triangle meshes, numpy arrays in and out.
#include "bindings.h"

PYBIND11_MODULE(ccbn, m) {
    m.doc() =
        "Capacity-constrained blue-noise sampling on surfaces: n points on a triangle mesh, each owning exactly its "
        "share of the surface (its restricted power cell), irregularly placed (blue noise).";
    m.attr("__version__") = CCBN_VERSION;
    ccbn::python::bind_errors(m);
    ccbn::python::bind_mesh(m);
    ccbn::python::bind_sample(m);
    ccbn::python::bind_measures(m);
}
