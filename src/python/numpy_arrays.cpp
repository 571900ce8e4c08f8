#include "numpy_arrays.h"

#include <algorithm>
#include <cmath>

#include "mesh/mesh_loader.h"
#include "util/errors.h"

namespace ccbn::python {
namespace {

/// `object` as a numpy array of `kind` ('f' float, 'i' integer, 'n' either),
/// ndim 2 with `columns` columns (or ndim 1 if columns is 0).
py::array checked_array(const py::handle& object, char kind, int columns, const char* name) {
    py::array array = py::array::ensure(object);
    if (!array) throw InputError(name, "must be a numpy array (or a nested list)");
    const char actual = array.dtype().kind();
    const bool integer = actual == 'i' || actual == 'u';
    const bool ok = kind == 'f' ? actual == 'f' : kind == 'i' ? integer : (integer || actual == 'f');
    if (!ok)
        throw InputError(name, std::string("must hold ") + (kind == 'f' ? "floats" : kind == 'i' ? "integers" : "numbers") +
                                   ", not dtype " + std::string(py::str(array.dtype())));
    const std::string shape = columns > 0 ? "(k, " + std::to_string(columns) + ")" : "(k,)";
    if (columns > 0 ? (array.ndim() != 2 || array.shape(1) != columns) : array.ndim() != 1)
        throw InputError(name, "must have shape " + shape + ", not " + std::string(py::str(py::tuple(array.attr("shape")))));
    return array;
}

template <class T>
py::capsule owner_of(std::vector<T>* data) {
    return py::capsule(data, [](void* p) { delete static_cast<std::vector<T>*>(p); });
}

}  // namespace

SurfaceMesh mesh_from_arrays(const py::handle& V, const py::handle& F) {
    SurfaceMesh mesh;
    mesh.positions = points_from_array(V, "V");
    py::array faces = checked_array(F, 'i', 3, "F");
    const auto converted = py::array_t<std::int64_t, py::array::c_style | py::array::forcecast>::ensure(faces);
    auto f = converted.unchecked<2>();
    mesh.triangles.resize(f.shape(0));
    for (py::ssize_t t = 0; t < f.shape(0); ++t)
        for (int k = 0; k < 3; ++k) {
            const std::int64_t index = f(t, k);
            if (index < 0 || index >= static_cast<std::int64_t>(mesh.positions.size()))
                throw InputError("F", "face " + std::to_string(t) + " refers to vertex " + std::to_string(index) +
                                          " but V has " + std::to_string(mesh.positions.size()) + " rows");
            mesh.triangles[t][k] = static_cast<int>(index);
        }
    mesh.density.assign(mesh.positions.size(), 1.0);
    validate_mesh(mesh, "V, F");
    order_spatially(mesh);
    return mesh;
}

std::vector<Vec3> points_from_array(const py::handle& object, const char* name) {
    py::array array = checked_array(object, 'f', 3, name);
    const auto converted = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(array);
    auto a = converted.unchecked<2>();
    std::vector<Vec3> points(a.shape(0));
    for (py::ssize_t i = 0; i < a.shape(0); ++i) {
        points[i] = Vec3(a(i, 0), a(i, 1), a(i, 2));
        if (!points[i].allFinite()) throw InputError(name, "row " + std::to_string(i) + " is not finite");
    }
    return points;
}

std::vector<double> values_from_array(const py::handle& object, size_t count, const char* name) {
    py::array array = checked_array(object, 'n', 0, name);
    if (count > 0 && static_cast<size_t>(array.shape(0)) != count)
        throw InputError(name, "has " + std::to_string(array.shape(0)) + " values, expected " + std::to_string(count));
    const auto converted = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(array);
    auto a = converted.unchecked<1>();
    std::vector<double> values(a.shape(0));
    for (py::ssize_t i = 0; i < a.shape(0); ++i) {
        values[i] = a(i);
        if (!std::isfinite(values[i])) throw InputError(name, "value " + std::to_string(i) + " is not finite");
    }
    return values;
}

std::vector<std::pair<int, int>> pairs_from_array(const py::handle& object, const char* name) {
    py::array array = checked_array(object, 'i', 2, name);
    const auto converted = py::array_t<std::int64_t, py::array::c_style | py::array::forcecast>::ensure(array);
    auto a = converted.unchecked<2>();
    std::vector<std::pair<int, int>> pairs(a.shape(0));
    for (py::ssize_t i = 0; i < a.shape(0); ++i) pairs[i] = {static_cast<int>(a(i, 0)), static_cast<int>(a(i, 1))};
    return pairs;
}

py::array_t<double> rows_view(const std::vector<Vec3>& rows, const py::handle& owner) {
    static_assert(sizeof(Vec3) == 3 * sizeof(double), "Vec3 rows must be contiguous");
    return py::array_t<double>({static_cast<py::ssize_t>(rows.size()), py::ssize_t(3)},
                               {static_cast<py::ssize_t>(sizeof(Vec3)), static_cast<py::ssize_t>(sizeof(double))},
                               rows.empty() ? nullptr : rows.front().data(), owner);
}

py::array_t<double> values_view(const std::vector<double>& values, const py::handle& owner) {
    return py::array_t<double>({static_cast<py::ssize_t>(values.size())}, {static_cast<py::ssize_t>(sizeof(double))},
                               values.data(), owner);
}

py::array_t<std::int32_t> ints_view(const std::vector<int>& values, const py::handle& owner) {
    static_assert(sizeof(int) == sizeof(std::int32_t), "int must be 32 bits");
    return py::array_t<std::int32_t>({static_cast<py::ssize_t>(values.size())}, {static_cast<py::ssize_t>(sizeof(int))},
                                     reinterpret_cast<const std::int32_t*>(values.data()), owner);
}

py::array_t<double> owning_array(std::vector<double> values) {
    auto* data = new std::vector<double>(std::move(values));
    return values_view(*data, owner_of(data));
}

py::array_t<std::int32_t> owning_array(std::vector<int> values) {
    auto* data = new std::vector<int>(std::move(values));
    return ints_view(*data, owner_of(data));
}

py::array_t<std::int32_t> owning_pairs(std::vector<std::pair<int, int>> pairs) {
    auto* data = new std::vector<int>();
    data->reserve(2 * pairs.size());
    for (const auto& [a, b] : pairs) data->push_back(a), data->push_back(b);
    return py::array_t<std::int32_t>({static_cast<py::ssize_t>(pairs.size()), py::ssize_t(2)},
                                     {static_cast<py::ssize_t>(2 * sizeof(int)), static_cast<py::ssize_t>(sizeof(int))},
                                     reinterpret_cast<const std::int32_t*>(data->data()), owner_of(data));
}

py::array_t<std::int32_t> owning_triangles(const std::vector<Triangle>& triangles) {
    auto* data = new std::vector<int>();
    data->reserve(3 * triangles.size());
    for (const Triangle& t : triangles) data->insert(data->end(), t.begin(), t.end());
    return py::array_t<std::int32_t>({static_cast<py::ssize_t>(triangles.size()), py::ssize_t(3)},
                                     {static_cast<py::ssize_t>(3 * sizeof(int)), static_cast<py::ssize_t>(sizeof(int))},
                                     reinterpret_cast<const std::int32_t*>(data->data()), owner_of(data));
}

py::object to_python(const nlohmann::json& value) {
    switch (value.type()) {
        case nlohmann::json::value_t::object: {
            py::dict dict;
            for (const auto& [key, item] : value.items()) dict[py::str(key)] = to_python(item);
            return std::move(dict);
        }
        case nlohmann::json::value_t::array: {
            const bool numbers = !value.empty() && std::all_of(value.begin(), value.end(), [](const nlohmann::json& v) {
                return v.is_number();
            });
            if (numbers) return owning_array(value.get<std::vector<double>>());
            py::list list;
            for (const auto& item : value) list.append(to_python(item));
            return std::move(list);
        }
        case nlohmann::json::value_t::string: return py::str(value.get<std::string>());
        case nlohmann::json::value_t::boolean: return py::bool_(value.get<bool>());
        case nlohmann::json::value_t::number_integer:
        case nlohmann::json::value_t::number_unsigned: return py::int_(value.get<long long>());
        case nlohmann::json::value_t::number_float: return py::float_(value.get<double>());
        default: return py::none();
    }
}

}  // namespace ccbn::python
