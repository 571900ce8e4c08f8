// The `ccbn` Python module: capacity-constrained blue-noise sampling on
// triangle meshes, numpy arrays in and out.
#include <cstdlib>

#include "bindings.h"
#include "util/memory_reuse.h"

PYBIND11_MODULE(ccbn, m) {
    m.doc() =
        "Capacity-constrained blue-noise sampling on surfaces: n points on a triangle mesh, each owning exactly its "
        "share of the surface (its restricted power cell), irregularly placed (blue noise).";
    m.attr("__version__") = CCBN_VERSION;
    // As the binaries do: each diagram allocates tens of megabytes and frees
    // them, and faulting them in afresh costs a fifth of a run here (bunny,
    // 10K points: 1.70 s against 2.25 s). The process's RSS then does not
    // shrink after a run; CCBN_RETURN_FREED_MEMORY=1 keeps glibc's default.
    if (!std::getenv("CCBN_RETURN_FREED_MEMORY")) ccbn::keep_freed_memory_for_reuse();
    ccbn::python::bind_errors(m);
    ccbn::python::bind_mesh(m);
    ccbn::python::bind_sample(m);
    ccbn::python::bind_measures(m);
    ccbn::python::bind_remesh(m);
}
