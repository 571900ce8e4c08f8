#include <pybind11/stl.h>

#include "bindings.h"
#include "density/density_field.h"
#include "mesh/mesh_loader.h"
#include "numpy_arrays.h"

namespace ccbn::python {
namespace {

/// A mesh file as loaded: its arrays are views of the loaded data.
struct PyMesh {
    LoadedMesh loaded;
    MeshTopology topology;
    std::string path;
};

}  // namespace

void bind_mesh(py::module_& m) {
    py::class_<PyMesh>(m, "Mesh", "A triangle mesh read from a file (polygons triangulated, coordinates as written).")
        .def_property_readonly(
            "vertices", [](py::object self) { return rows_view(self.cast<PyMesh&>().loaded.mesh.positions, self); },
            "float64 (nv, 3), a view")
        .def_property_readonly(
            "faces",
            [](py::object self) {
                const std::vector<Triangle>& t = self.cast<PyMesh&>().loaded.mesh.triangles;
                return py::array_t<std::int32_t>({static_cast<py::ssize_t>(t.size()), py::ssize_t(3)},
                                                 {static_cast<py::ssize_t>(sizeof(Triangle)), py::ssize_t(sizeof(int))},
                                                 reinterpret_cast<const std::int32_t*>(t.data()), self);
            },
            "int32 (nf, 3), a view")
        .def_property_readonly(
            "density",
            [](py::object self) -> py::object {
                const PyMesh& mesh = self.cast<PyMesh&>();
                if (!mesh.loaded.density_from_file) return py::none();
                return values_view(mesh.loaded.mesh.density, self);
            },
            "float64 (nv,): the file's PLY property `density`, or None")
        .def_property_readonly("path", [](const PyMesh& mesh) { return mesh.path; })
        .def_property_readonly("topology_summary", [](const PyMesh& mesh) { return describe(mesh.topology); })
        .def("__repr__", [](const PyMesh& mesh) {
            return "<ccbn.Mesh " + mesh.path + ": " + describe(mesh.topology) + ">";
        });

    m.def(
        "load_mesh",
        [](const std::string& path) {
            PyMesh mesh;
            {
                py::gil_scoped_release release;
                mesh.loaded = ccbn::load_mesh(path);
                mesh.topology = analyze_topology(mesh.loaded.mesh);
            }
            mesh.path = path;
            return mesh;
        },
        py::arg("path"),
        "Reads an OFF, OBJ, PLY or STL file. Raises OSError if it cannot be opened, ValueError if it is malformed.");

    m.def(
        "density",
        [](py::handle V, py::handle F, const std::string& mode) {
            SurfaceMesh mesh = mesh_from_arrays(V, F);
            {
                py::gil_scoped_release release;
                apply_density(mesh, parse_density_spec(mode));
            }
            return owning_array(std::move(mesh.density));
        },
        py::arg("V"), py::arg("F"), py::arg("mode"),
        "The sampling density per vertex: 'uniform', 'lfs[:RATIO]' (1/lfs^2) or 'curvature[:RATIO]', as ccbn density.");
}

}  // namespace ccbn::python
