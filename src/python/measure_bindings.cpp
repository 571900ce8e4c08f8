#include <pybind11/stl.h>

#include "analysis/point_set_analysis.h"
#include "bindings.h"
#include "io/analysis_report.h"
#include "mesh/mesh_loader.h"
#include "numpy_arrays.h"
#include "rpd/restricted_power_diagram.h"
#include "util/errors.h"

namespace ccbn::python {
namespace {

/// The mesh and the weighted points the measures take.
struct MeasureInput {
    SurfaceMesh mesh;
    std::vector<Vec3> points;
    std::vector<double> weights;
};

MeasureInput measure_input(py::handle V, py::handle F, py::handle points, const py::object& weights,
                           const py::object& density) {
    MeasureInput in{mesh_from_arrays(V, F), points_from_array(points, "points"), {}};
    if (in.points.empty()) throw InputError("points", "needs at least one point");
    in.weights = weights.is_none() ? std::vector<double>(in.points.size(), 0.0)
                                   : values_from_array(weights, in.points.size(), "weights");
    if (!density.is_none()) {
        in.mesh.density = values_from_array(density, in.mesh.positions.size(), "density");
        validate_mesh(in.mesh, "density");
    }
    return in;
}

}  // namespace

void bind_measures(py::module_& m) {
    m.def(
        "rpd",
        [](py::handle V, py::handle F, py::handle points, const py::object& weights, const py::object& density) {
            const MeasureInput in = measure_input(V, F, points, weights, density);
            RestrictedPowerDiagram rpd;
            {
                py::gil_scoped_release release;
                rpd = compute_restricted_power_diagram(in.mesh, in.points, in.weights);
            }
            std::vector<std::pair<int, int>> pairs;
            for (const NeighbourPair& p : rpd.neighbours) pairs.emplace_back(p.i, p.j);
            return py::make_tuple(owning_array(std::move(rpd.capacity)), owning_array(std::move(rpd.valence)),
                                  owning_pairs(std::move(pairs)));
        },
        py::arg("V"), py::arg("F"), py::arg("points"), py::arg("weights") = py::none(), py::arg("density") = py::none(),
        "The restricted power diagram of the weighted points: (capacity (n,), valence (n,) int32, neighbour pairs (k, 2) "
        "int32).");

    m.def(
        "analyze",
        [](py::handle V, py::handle F, py::handle points, const py::object& weights, const py::object& targets,
           const py::object& density, bool spectrum) {
            const MeasureInput in = measure_input(V, F, points, weights, density);
            const std::vector<double> target =
                targets.is_none() ? std::vector<double>() : values_from_array(targets, in.points.size(), "targets");
            AnalysisOptions options;
            options.spectrum = spectrum;
            nlohmann::json json;
            {
                py::gil_scoped_release release;
                json = analysis_json(analyze_point_set(in.mesh, in.points, in.weights, target, options));
            }
            return to_python(json);
        },
        py::arg("V"), py::arg("F"), py::arg("points"), py::arg("weights") = py::none(), py::arg("targets") = py::none(),
        py::arg("density") = py::none(), py::arg("spectrum") = true,
        "The measures of `ccbn analyze` for any point set on the mesh, as a dict of numbers and arrays.");
}

}  // namespace ccbn::python
