#include <pybind11/stl.h>

#include "bindings.h"
#include "io/remesh_report.h"
#include "numpy_arrays.h"
#include "remesh/surface_remeshing.h"
#include "sample_arguments.h"
#include "util/errors.h"

namespace ccbn::python {
namespace {

struct PyRemesh {
    RemeshRun run;
};

py::object remesh(py::handle V, py::handle F, const py::object& n, std::uint64_t seed, const py::object& density,
                  const py::object& features, const py::object& points, const py::object& weights, double noise,
                  double capacity_tol, const py::object& threads, const py::object& progress, const py::kwargs& options) {
    auto owned = std::make_unique<PyRemesh>();
    SurfaceMesh mesh = mesh_from_arrays(V, F);
    apply_density_argument(mesh, density);
    const std::shared_ptr<const FeatureCurves> curves = features_argument(mesh, features);
    const auto limit = thread_limit(threads);
    if (!points.is_none()) {  // as `ccbn remesh --points`
        if (!n.is_none()) throw InputError("n", "give n or points, not both");
        const std::vector<Vec3> sites = points_from_array(points, "points");
        const std::vector<double> w =
            weights.is_none() ? std::vector<double>(sites.size(), 0.0) : values_from_array(weights, sites.size(), "weights");
        if (sites.empty()) throw InputError("points", "needs at least one point");
        const FeatureCurves with_boundary = remesh_features(mesh, curves ? *curves : FeatureCurves());
        py::gil_scoped_release release;
        owned->run.remesh = remesh_from_points(mesh, sites, w, {}, with_boundary);
        owned->run.mesh = std::move(mesh);
        return py::cast(std::move(owned));
    }
    if (n.is_none()) throw InputError("n", "give the number of points (or points=)");
    SampleRequest request;
    request.n = point_count_argument(n);
    request.seed = seed;
    request.params = optimizer_params("remesh", noise, capacity_tol, options);
    request.features = curves;
    const SampleProgress step_hook = python_progress(progress);
    {
        py::gil_scoped_release release;
        owned->run = remesh_surface(mesh, request, step_hook);
    }
    if (PyErr_Occurred()) throw py::error_already_set();
    return py::cast(std::move(owned));
}

}  // namespace

void bind_remesh(py::module_& m) {
    py::class_<PyRemesh, std::unique_ptr<PyRemesh>>(m, "Remesh", "The result of ccbn.remesh.")
        .def_property_readonly("V", [](py::object self) { return rows_view(self.cast<PyRemesh&>().run.remesh.positions, self); },
                               "float64 (n, 3): the points, vertex i is point i")
        .def_property_readonly("F", [](const PyRemesh& r) { return owning_triangles(r.run.remesh.triangles); },
                               "int32 (m, 3): triangles turning like the input's")
        .def_property_readonly(
            "weights", [](py::object self) { return values_view(self.cast<PyRemesh&>().run.sample.weights, self); },
            "float64 (n,): the sample's power weights (empty for points=)")
        .def_property_readonly("report", [](const PyRemesh& r) { return to_python(remesh_run_json(r.run)); },
                               "The JSON report of ccbn remesh --report, as a dict")
        .def("__repr__", [](const PyRemesh& r) {
            const SurfaceTopology& t = r.run.remesh.measures.output;
            return "<ccbn.Remesh " + std::to_string(t.vertices) + " vertices, " + std::to_string(t.triangles) +
                   " triangles, genus " + std::to_string(t.genus) + (r.run.remesh.measures.topology_kept() ? "" : ", topology NOT kept") + ">";
        });

    m.def("remesh", &remesh, py::arg("V"), py::arg("F"), py::arg("n") = py::none(), py::kw_only(), py::arg("seed") = 1,
          py::arg("density") = py::none(), py::arg("features") = py::none(), py::arg("points") = py::none(),
          py::arg("weights") = py::none(), py::arg("noise") = kRemeshNoise, py::arg("capacity_tol") = 1e-6,
          py::arg("threads") = py::none(), py::arg("progress") = py::none(),
          R"doc(The restricted regular triangulation of n ccbn points on the mesh (V, F), as `ccbn remesh` gives it for
the same seed and options: each vertex is a point, each triangle where three cells meet.

points, weights: triangulate these (as `ccbn remesh --points`) instead of sampling.
noise: the randomness step's sigma, 0.2 here (ccbn.sample: 0.3) for fewer small angles.
The other arguments are those of ccbn.sample. The result's report says whether the topology is the input's, the
angles, the Hausdorff distance and the repairs.)doc");
}

}  // namespace ccbn::python
