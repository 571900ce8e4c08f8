#include <pybind11/stl.h>
#include <tbb/global_control.h>

#include <cstdio>
#include <optional>

#include "analysis/point_set_analysis.h"
#include "bindings.h"
#include "sample_arguments.h"
#include "density/density_field.h"
#include "io/sample_output.h"
#include "numpy_arrays.h"
#include "optimize/capacity_optimizer.h"
#include "optimize/optimizer_param_table.h"
#include "sampling/point_classes.h"
#include "sampling/surface_sampling.h"
#include "util/errors.h"

namespace ccbn::python {

int point_count_argument(const py::object& n) {
    if (py::isinstance<py::bool_>(n) || !PyIndex_Check(n.ptr()))
        throw py::type_error("n must be a whole number, not " + py::type::of(n).attr("__name__").cast<std::string>());
    const auto whole = py::reinterpret_steal<py::int_>(PyNumber_Index(n.ptr()));
    if (!whole) throw py::error_already_set();
    const std::string problem = point_count_text_problem(py::repr(whole).cast<std::string>());
    if (!problem.empty()) throw InputError("n", problem);
    return whole.cast<int>();
}

/// `density`: None (1), a mode string as --density takes, or one value per vertex.
std::string apply_density_argument(SurfaceMesh& mesh, const py::object& density) {
    if (density.is_none()) return "uniform";
    if (py::isinstance<py::str>(density)) {
        const std::string spec = density.cast<std::string>();
        std::string note;
        {
            py::gil_scoped_release release;
            note = apply_density(mesh, parse_density_spec(spec));
        }
        if (!note.empty() && PyErr_WarnEx(PyExc_UserWarning, note.c_str(), 1) != 0) throw py::error_already_set();
        return spec;
    }
    mesh.density = values_from_array(density, mesh.positions.size(), "density");
    validate_mesh(mesh, "density");
    return "array";
}

std::shared_ptr<const FeatureCurves> features_argument(const SurfaceMesh& mesh, const py::object& features) {
    if (features.is_none()) return nullptr;
    if (py::isinstance<py::str>(features))
        return std::make_shared<const FeatureCurves>(feature_curves_for(mesh, features.cast<std::string>()));
    if (py::isinstance<py::float_>(features) || py::isinstance<py::int_>(features)) {
        char spec[64];
        std::snprintf(spec, sizeof spec, "auto:%.17g", features.cast<double>());
        return std::make_shared<const FeatureCurves>(feature_curves_for(mesh, spec));
    }
    const auto pairs = pairs_from_array(features, "features");
    return std::make_shared<const FeatureCurves>(feature_curves_from_edges(
        mesh, pairs, "features", [](size_t k) { return "edge " + std::to_string(k) + ": "; }));
}

std::vector<double> ratios_argument(const py::object& values, const char* name) {
    if (values.is_none()) return {};
    std::vector<double> ratios = values_from_array(values, 0, name);
    for (double r : ratios)
        if (!(r > 0)) throw InputError(name, "every value must be positive");
    if (ratios.empty()) throw InputError(name, "needs at least one class");
    return ratios;
}

/// Keyword arguments named as the command line's options ("max_weight_iterations").
OptimizerParams optimizer_params(const char* function, double noise, double capacity_tol, const py::kwargs& options) {
    OptimizerParams p;
    p.noise_sigma = noise;
    p.capacity_tolerance = capacity_tol;
    for (const auto& [key, value] : options) {
        const std::string name = key.cast<std::string>();
        if (name == "vertex_step") p.vertex_step = parse_vertex_step(value.cast<std::string>());
        else if (name == "step_rule") p.step_rule = parse_step_rule(value.cast<std::string>());
        else if (name == "solver") p.solver = parse_linear_solver(value.cast<std::string>());
        else {
            std::string option = name;
            std::replace(option.begin(), option.end(), '_', '-');
            const auto& fields = optimizer_param_fields();
            auto field = std::find_if(fields.begin(), fields.end(), [&](const auto& f) { return option == f.name; });
            if (field == fields.end() || option == "noise" || option == "capacity-tol")
                throw py::type_error(std::string(function) + "() got an unexpected keyword argument '" + name + "'");
            if (field->real) {
                p.*field->real = value.cast<double>();
            } else {
                if (!py::isinstance<py::int_>(value) || py::isinstance<py::bool_>(value))
                    throw InputError(name, "must be an integer");
                p.*field->count = value.cast<int>();
            }
        }
    }
    validate(p);
    return p;
}

std::unique_ptr<tbb::global_control> thread_limit(const py::object& threads) {
    if (threads.is_none()) return nullptr;
    const int count = threads.cast<int>();
    if (count < 1) throw InputError("threads", "must be at least 1 (or None for all cores)");
    return std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism, count);
}

/// Between steps, with the GIL: Ctrl-C, then the user's progress callback.
/// A Python exception (KeyboardInterrupt included) stops the run and stays
/// set for the caller to raise.
SampleProgress python_progress(const py::object& progress) {
    return [progress](const SampleStep& step) -> std::optional<std::string> {
        py::gil_scoped_acquire acquire;
        if (PyErr_Occurred()) return std::string("stopped by a Python exception");  // raised when the run returns
        if (PyErr_CheckSignals() != 0) return std::string("interrupted (KeyboardInterrupt)");
        if (progress.is_none()) return std::nullopt;
        try {
            const py::object go_on = progress(step.phase, step.step, step.capacity_rel_std);
            if (!go_on.is_none() && !go_on.cast<bool>()) return std::string("cancelled by the progress callback");
        } catch (py::error_already_set& e) {
            e.restore();
            return std::string("stopped by an exception in the progress callback");
        }
        return std::nullopt;
    };
}

namespace {

/// A finished run; its arrays are views of the result it holds.
struct PySample {
    SampleRequest request;
    SampleResult result;
    std::shared_ptr<const SurfaceMesh> mesh;
    std::string density_name;
    py::object report;  ///< computed on first access
};

py::object sample(py::handle V, py::handle F, const py::object& n, std::uint64_t seed, const py::object& density,
                  const std::string& method, const py::object& classes, const py::object& class_shares,
                  const py::object& features, double noise, double capacity_tol, const py::object& threads,
                  const py::object& progress, const py::kwargs& options) {
    auto owned = std::make_unique<PySample>();
    SampleRequest& request = owned->request;
    SurfaceMesh mesh = mesh_from_arrays(V, F);
    owned->density_name = apply_density_argument(mesh, density);
    request.n = point_count_argument(n);
    request.seed = seed;
    request.method = parse_sampling_method(method);
    request.params = optimizer_params("sample", noise, capacity_tol, options);
    request.classes = point_classes(ratios_argument(classes, "classes"), ratios_argument(class_shares, "class_shares"),
                                    "class_shares");
    request.features = features_argument(mesh, features);
    owned->mesh = std::make_shared<const SurfaceMesh>(std::move(mesh));
    const auto limit = thread_limit(threads);
    const SampleProgress step_hook = python_progress(progress);
    {
        py::gil_scoped_release release;
        owned->result = sample_surface(*owned->mesh, request, step_hook);
    }
    if (PyErr_Occurred()) throw py::error_already_set();
    return py::cast(std::move(owned));
}

}  // namespace

void bind_sample(py::module_& m) {
    py::class_<PySample, std::unique_ptr<PySample>>(m, "Sample", "The result of ccbn.sample; arrays are views.")
        .def_property_readonly("points", [](py::object self) { return rows_view(self.cast<PySample&>().result.points, self); },
                               "float64 (n, 3)")
        .def_property_readonly("face", [](py::object self) { return ints_view(self.cast<PySample&>().result.face, self); },
                               "int32 (n,): the mesh triangle of each point")
        .def_property_readonly(
            "barycentric", [](py::object self) { return rows_view(self.cast<PySample&>().result.barycentric, self); },
            "float64 (n, 3): points = b0 V[F[face, 0]] + b1 V[F[face, 1]] + b2 V[F[face, 2]]")
        .def_property_readonly("weights", [](py::object self) { return values_view(self.cast<PySample&>().result.weights, self); },
                               "float64 (n,): power weights (0 for the baselines)")
        .def_property_readonly(
            "capacity", [](py::object self) { return values_view(self.cast<PySample&>().result.diagram.capacity, self); },
            "float64 (n,): integral of the density over each point's restricted power cell")
        .def_property_readonly("target", [](py::object self) { return values_view(self.cast<PySample&>().result.targets, self); },
                               "float64 (n,): each point's target capacity")
        .def_property_readonly(
            "point_class",
            [](py::object self) -> py::object {
                const PySample& s = self.cast<PySample&>();
                if (s.result.point_class.empty()) return py::none();
                return ints_view(s.result.point_class, self);
            },
            "int32 (n,) with classes, else None")
        .def_property_readonly("converged", [](const PySample& s) { return s.result.converged; })
        .def_property_readonly("message", [](const PySample& s) { return s.result.message; })
        .def_property_readonly("method", [](const PySample& s) { return std::string(to_string(s.result.method)); })
        .def_property_readonly("seconds", [](const PySample& s) { return s.result.seconds; })
        .def_property_readonly(
            "report",
            [](PySample& s) {
                if (!s.report) {
                    nlohmann::json report;
                    {
                        py::gil_scoped_release release;
                        const PointSetAnalysis analysis =
                            analyze_point_set(*s.mesh, s.result.points, s.result.diagram, s.result.targets);
                        report = sample_report(s.request, s.result, *s.mesh, analysis, "<arrays>", s.density_name);
                    }
                    s.report = to_python(report);
                }
                return s.report;
            },
            "The JSON report of ccbn sample --report, as a dict (computed on first access)")
        .def("__len__", [](const PySample& s) { return s.result.points.size(); })
        .def("__repr__", [](const PySample& s) {
            return "<ccbn.Sample " + std::to_string(s.result.points.size()) + " " + to_string(s.result.method) +
                   " points, " + (s.result.converged ? "converged" : "stopped short: " + s.result.message) + ">";
        });

    m.def("sample", &sample, py::arg("V"), py::arg("F"), py::arg("n"), py::kw_only(), py::arg("seed") = 1,
          py::arg("density") = py::none(), py::arg("method") = "ccbn", py::arg("classes") = py::none(),
          py::arg("class_shares") = py::none(), py::arg("features") = py::none(), py::arg("noise") = 0.3,
          py::arg("capacity_tol") = 1e-6, py::arg("threads") = py::none(), py::arg("progress") = py::none(),
          R"doc(n capacity-constrained blue-noise points on the mesh (V, F), as `ccbn sample` gives them for the
same seed and options.

density: None (uniform), 'uniform', 'lfs[:RATIO]', 'curvature[:RATIO]', a file, or one value per vertex.
method: 'ccbn', 'cvt', 'capcvt', 'poisson' or 'random'.
classes, class_shares: multi-capacity ratios and shares of the points, e.g. [1, 2] and [3, 1].
features: None, 'auto', 'auto:ANGLE', an angle in degrees, or (k, 2) vertex index pairs of feature edges.
threads: None (all cores) or a count.
progress(phase, step, capacity_std): called between steps; returning False stops the run, which keeps its best
state (converged False); a baseline stopped so raises CancelledError. Ctrl-C raises KeyboardInterrupt within a step.
Other keywords are the optimizer options of `ccbn sample` with underscores: alpha1, max_weight_iterations,
vertex_step='lbfgs', ...)doc");
}

}  // namespace ccbn::python
