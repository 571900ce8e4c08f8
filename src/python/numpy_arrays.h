#pragma once
// numpy arrays in and out of the engine. In: checked for shape, dtype and
// values, with a ValueError that says what is wrong. Out: views onto
// vectors that a Python object owns, so nothing is copied.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "mesh/surface_mesh.h"

namespace ccbn::python {

namespace py = pybind11;

/// V (nv, 3) of floats and F (nf, 3) of integers as the engine's mesh
/// (density 1, spatial orders set), checked as load_mesh checks a file.
/// \throw py::value_error (via InputError) naming the array and the reason.
SurfaceMesh mesh_from_arrays(const py::handle& V, const py::handle& F);

/// (n, 3) floats, all finite.
std::vector<Vec3> points_from_array(const py::handle& array, const char* name);
/// (count,) floats, all finite; count 0: any length.
std::vector<double> values_from_array(const py::handle& array, size_t count, const char* name);
/// (k, 2) integers.
std::vector<std::pair<int, int>> pairs_from_array(const py::handle& array, const char* name);

/// Views of data that `owner` keeps alive.
py::array_t<double> rows_view(const std::vector<Vec3>& rows, const py::handle& owner);
py::array_t<double> values_view(const std::vector<double>& values, const py::handle& owner);
py::array_t<std::int32_t> ints_view(const std::vector<int>& values, const py::handle& owner);

/// A new array that owns `values`.
py::array_t<double> owning_array(std::vector<double> values);
py::array_t<std::int32_t> owning_array(std::vector<int> values);
py::array_t<std::int32_t> owning_pairs(std::vector<std::pair<int, int>> pairs);
/// (m, 3) int32: triangles as vertex indices.
py::array_t<std::int32_t> owning_triangles(const std::vector<Triangle>& triangles);

/// JSON as Python: objects as dicts, and lists of numbers as numpy arrays
/// (the measures' curves and histograms).
py::object to_python(const nlohmann::json& value);

}  // namespace ccbn::python
