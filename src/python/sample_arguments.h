#pragma once
// The keyword arguments ccbn.sample and ccbn.remesh share, turned into the
// core's request the way the command line's options are.
#include <pybind11/pybind11.h>
#include <memory>
#include <string>
#include <tbb/global_control.h>
#include <vector>

#include "features/feature_curves.h"
#include "optimize/optimizer_params.h"
#include "sampling/surface_sampling.h"

namespace ccbn::python {

namespace py = pybind11;

/// `n` as a point count: an int (or anything with __index__, numpy's ints),
/// not a float or a bool, of at most kMaxPointCount, however large, so that
/// n=10**11 is a ValueError naming the limit, not pybind11's TypeError.
int point_count_argument(const py::object& n);
/// `density`: None (1), a mode string as --density takes, or one value per
/// vertex; returns its name for reports.
std::string apply_density_argument(SurfaceMesh& mesh, const py::object& density);
/// None, 'auto', 'auto:ANGLE', an angle, or (k, 2) vertex index pairs.
std::shared_ptr<const FeatureCurves> features_argument(const SurfaceMesh& mesh, const py::object& features);
std::vector<double> ratios_argument(const py::object& values, const char* name);
/// Keyword arguments named as the command line's options ("max_weight_iterations");
/// `function` names the call in the TypeError for an unknown one.
OptimizerParams optimizer_params(const char* function, double noise, double capacity_tol, const py::kwargs& options);
std::unique_ptr<tbb::global_control> thread_limit(const py::object& threads);
/// Between steps, with the GIL: Ctrl-C, then the user's progress callback.
SampleProgress python_progress(const py::object& progress);

}  // namespace ccbn::python
