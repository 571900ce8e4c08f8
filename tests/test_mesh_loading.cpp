// Mesh input: the formats, the density sources, and every bad-input reason.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cstring>
#include <filesystem>

// GCC 12 flags OpenMesh's property containers with a false -Wmaybe-uninitialized.
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include <OpenMesh/Core/IO/MeshIO.hh>
#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>
#include <fstream>
#include <sstream>

#include "bad_mesh_files.h"
#include "mesh/mesh_loader.h"
#include "temp_dir.h"
#include "util/errors.h"

namespace ccbn {
namespace {

using test::append;
using test::binary_stl;
using test::kStlFacet;

const std::string kTetra = "OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n";
const std::string kPlyHeader = "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                               "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n";

std::string error_of(const std::string& path, const std::string& density = "") {
    try {
        load_mesh(path, density);
    } catch (const InputError& e) {
        return e.what();
    }
    return "";
}

TEST(MeshLoading, ReadsSphereWithCommentsBeforeTheHeader) {
    LoadedMesh m = load_mesh(CCBN_ASSETS_DIR "/sphere966.off");
    EXPECT_EQ(m.mesh.vertex_count(), 926);
    EXPECT_EQ(m.mesh.triangle_count(), 1848);
    EXPECT_EQ(analyze_topology(m.mesh).boundary_edges, 0);
    EXPECT_EQ(analyze_topology(m.mesh).components, 1);
    for (double rho : m.mesh.density) EXPECT_EQ(rho, 1.0);
}

TEST(MeshLoading, ReadsAndCountsTheSharedMeshes) {
    const std::string dir = CCBN_SHARED_MESHES_DIR;
    if (!std::filesystem::exists(dir + "/mushroom.off")) GTEST_SKIP() << "shared meshes not present";
    LoadedMesh mushroom = load_mesh(dir + "/mushroom.off");
    EXPECT_EQ(mushroom.mesh.triangle_count(), 4608);
    EXPECT_EQ(analyze_topology(mushroom.mesh).boundary_edges, 64);
    LoadedMesh eight = load_mesh(dir + "/eight.off");
    EXPECT_EQ(analyze_topology(eight.mesh).boundary_edges, 0);
    // Closed triangle mesh: V - E + F = V - F/2 = 2 - 2 genus, genus 2.
    EXPECT_EQ(eight.mesh.vertex_count() - eight.mesh.triangle_count() / 2, -2);
}

// OpenMesh as an independent reader: the same counts, and coordinates equal
// to within its float rounding, on every shared mesh.
TEST(MeshLoading, AgreesWithOpenMeshOnTheSharedMeshes) {
    const std::string dir = CCBN_SHARED_MESHES_DIR;
    if (!std::filesystem::exists(dir)) GTEST_SKIP() << "shared meshes not present";
    int compared = 0;
    for (const auto& entry : std::filesystem::directory_iterator(dir)) {
        if (entry.path().extension() != ".off") continue;
        SCOPED_TRACE(entry.path().string());
        OpenMesh::TriMesh_ArrayKernelT<> reference;
        // OpenMesh wants the keyword first and no comment lines.
        std::ifstream text(entry.path());
        std::string line, contents;
        while (std::getline(text, line))
            if (line.find_first_not_of(" \t\r") != std::string::npos && line[line.find_first_not_of(" \t\r")] != '#')
                contents += line + "\n";
        std::istringstream stream(contents.substr(contents.find("OFF")));
        OpenMesh::IO::Options options;
        ASSERT_TRUE(OpenMesh::IO::read_mesh(reference, stream, ".off", options));
        LoadedMesh ours = load_mesh(entry.path().string());
        ASSERT_EQ(ours.mesh.vertex_count(), static_cast<int>(reference.n_vertices()));
        ASSERT_EQ(ours.mesh.triangle_count(), static_cast<int>(reference.n_faces()));
        for (auto v : reference.vertices())
            for (int axis = 0; axis < 3; ++axis) {
                const double mine = ours.mesh.positions[v.idx()][axis];
                EXPECT_NEAR(mine, reference.point(v)[axis], 6e-8 * std::abs(mine) + 1e-300);
            }
        ++compared;
    }
    EXPECT_GE(compared, 5);
}

TEST(MeshLoading, CoordinatesAreTheFilesNumbersNotFloats) {
    test::TempDir dir;
    // None of these is a float; 1e7 + 0.1 loses 0.1's last digits in a float entirely.
    const char* digits[] = {"0.1234567", "10000000.1", "-3.000001"};
    std::string off = "OFF\n3 1 0\n";
    for (int v = 0; v < 3; ++v) off += std::string(digits[v]) + " " + digits[(v + 1) % 3] + " " + digits[(v + 2) % 3] + "\n";
    off += "3 0 1 2\n";
    LoadedMesh m = load_mesh(dir.file("digits.off", off));
    for (int v = 0; v < 3; ++v)
        for (int axis = 0; axis < 3; ++axis) EXPECT_EQ(m.mesh.positions[v][axis], std::strtod(digits[(v + axis) % 3], nullptr));

    LoadedMesh obj = load_mesh(dir.file("digits.obj", "v 0.1234567 10000000.1 -3.000001\nv 1 0 0\nv 0 1 0\nf 1 2 3\n"));
    EXPECT_EQ(obj.mesh.positions[0], Vec3(0.1234567, 10000000.1, -3.000001));
    LoadedMesh ply = load_mesh(dir.file("digits.ply", kPlyHeader + "0.1234567 10000000.1 -3.000001\n1 0 0\n0 1 0\n3 0 1 2\n"));
    EXPECT_EQ(ply.mesh.positions[0], Vec3(0.1234567, 10000000.1, -3.000001));
    LoadedMesh stl = load_mesh(dir.file("digits.stl", "solid s\nfacet normal 0 0 1\nouter loop\nvertex 0.1234567 10000000.1 -3.000001\n"
                                                      "vertex 1 0 0\nvertex 0 1 0\nendloop\nendfacet\nendsolid s\n"));
    EXPECT_EQ(stl.mesh.positions[0], Vec3(0.1234567, 10000000.1, -3.000001));
}

TEST(MeshLoading, BinaryPlyKeepsDoublesAndFloatsAsStored) {
    test::TempDir dir;
    for (bool big : {false, true}) {
        std::string bytes = std::string("ply\nformat ") + (big ? "binary_big_endian" : "binary_little_endian") +
                            " 1.0\nelement vertex 3\nproperty double x\nproperty double y\nproperty float z\n"
                            "property ushort density\nelement face 1\nproperty list uchar uint vertex_indices\nend_header\n";
        const double xy[3][2] = {{1e7 + 0.1, 0.3}, {1e7 + 1.1, 0.3}, {1e7 + 0.1, 1.7}};
        for (int v = 0; v < 3; ++v) {
            append<double>(bytes, xy[v][0], big);
            append<double>(bytes, xy[v][1], big);
            append<float>(bytes, 0.1f, big);
            append<std::uint16_t>(bytes, static_cast<std::uint16_t>(v + 1), big);
        }
        append<std::uint8_t>(bytes, 3);
        for (std::uint32_t v = 0; v < 3; ++v) append<std::uint32_t>(bytes, v, big);
        LoadedMesh m = load_mesh(dir.file(big ? "big.ply" : "little.ply", bytes));
        ASSERT_EQ(m.mesh.vertex_count(), 3);
        EXPECT_EQ(m.mesh.positions[1], Vec3(1e7 + 1.1, 0.3, double(0.1f)));
        EXPECT_EQ(m.mesh.density[2], 3.0);  // an integer-typed density is a density
        EXPECT_NEAR(surface_area(m.mesh), 0.5 * 1.0 * 1.4, 1e-8);
    }
}

TEST(MeshLoading, ReadsObjPlyAndStlVariants) {
    test::TempDir dir;
    LoadedMesh q = load_mesh(dir.file("quad.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvt 0 0\nvn 0 0 1\n"
                                                  "g quad\nusemtl m\ns 1\nf 1/1/1 2/1/1 3//1 -1\n"));
    EXPECT_EQ(q.mesh.triangle_count(), 2);
    EXPECT_EQ(q.polygons_triangulated, 1);
    EXPECT_NEAR(surface_area(q.mesh), 1.0, 1e-15);

    LoadedMesh p = load_mesh(dir.file("tri.ply",
                                      "ply\nformat ascii 1.0\ncomment made by hand\nelement vertex 3\nproperty int x\n"
                                      "property int y\nproperty int z\nproperty float density\nelement face 1\n"
                                      "property list uchar int vertex_indices\nend_header\n0 0 0 1\n1 0 0 2\n0 1 0 3\n3 0 1 2\n"));
    ASSERT_EQ(p.mesh.vertex_count(), 3);
    EXPECT_EQ(p.mesh.density[2], 3.0);
    EXPECT_NEAR(density_integral(p.mesh), 0.5 * 2.0, 1e-12);  // area 1/2, mean density 2

    // Ascii STL: two facets sharing an edge are four vertices, not six.
    LoadedMesh s = load_mesh(dir.file("two.stl", "solid t\n" + kStlFacet +
                                                     "facet normal 0 0 1\nouter loop\nvertex 1 0 0\nvertex 1 1 0\n"
                                                     "vertex 0 1 0\nendloop\nendfacet\nendsolid t\n"));
    EXPECT_EQ(s.mesh.vertex_count(), 4);
    EXPECT_EQ(analyze_topology(s.mesh).boundary_edges, 4);
    EXPECT_NEAR(surface_area(s.mesh), 1.0, 1e-12);

    // Binary STL, even one whose header starts with "solid".
    std::string bytes = binary_stl({{{0, 0, 0, 2, 0, 0, 0, 2, 0}}, {{2, 0, 0, 2, 2, 0, 0, 2, 0}}});
    bytes.replace(0, 5, "solid");
    LoadedMesh b = load_mesh(dir.file("bin.stl", bytes));
    EXPECT_EQ(b.mesh.vertex_count(), 4);
    EXPECT_NEAR(surface_area(b.mesh), 4.0, 1e-12);

    // A coordinate beyond float range is still a double: no vertex dropped, no index shifted.
    LoadedMesh big = load_mesh(dir.file("big.obj", "v 0 0 0\nv 1e39 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 4\nf 1 2 3\n"));
    ASSERT_EQ(big.mesh.vertex_count(), 4);
    EXPECT_EQ(big.mesh.positions[1].x(), 1e39);
    EXPECT_EQ(big.mesh.triangles[0], (Triangle{0, 2, 3}));

    LoadedMesh bom = load_mesh(dir.file("bom.off", "\xEF\xBB\xBF" + kTetra));
    EXPECT_EQ(bom.mesh.triangle_count(), 4);
    LoadedMesh coff = load_mesh(dir.file("c.off", "COFF\n3 1 0\n0 0 0 255 0 0 255\n1 0 0 0 255 0 255\n0 1 0 0 0 255 255\n3 0 1 2\n"));
    EXPECT_EQ(coff.mesh.triangle_count(), 1);
}

TEST(MeshLoading, NonConvexPolygonsKeepTheirArea) {
    test::TempDir dir;
    // An L of area 3 listed from a corner that does not see the whole L: a
    // fan from it would cover area 4, part of it outside the face.
    LoadedMesh l = load_mesh(dir.file("l.obj", "v 0 2 0\nv 0 0 0\nv 2 0 0\nv 2 1 0\nv 1 1 0\nv 1 2 0\nf 1 2 3 4 5 6\n"));
    EXPECT_EQ(l.mesh.triangle_count(), 4);
    EXPECT_NEAR(surface_area(l.mesh), 3.0, 1e-14);
    for (int t = 0; t < l.mesh.triangle_count(); ++t) EXPECT_GT(triangle_normal(l.mesh, t).z(), 0.99);  // orientation kept
    // A dart (arrowhead) in a tilted plane (y = z), listed from a base corner:
    // the fan's first triangle would be the notch, which lies outside it.
    LoadedMesh dart = load_mesh(dir.file("dart.off", "OFF\n4 1 0\n0 0 0\n2 0.5 0.5\n4 0 0\n2 2 2\n4 0 1 2 3\n"));
    const double expected = 0.5 * Vec3(4, 0, 0).cross(Vec3(2, 2, 2)).norm() - 0.5 * Vec3(4, 0, 0).cross(Vec3(2, 0.5, 0.5)).norm();
    EXPECT_NEAR(surface_area(dart.mesh), expected, 1e-12);
    EXPECT_NE(error_of(dir.file("bowtie.obj", "v 0 0 0\nv 2 2 0\nv 2 0 0\nv 0 3 0\nf 1 2 3 4\n")).find("crosses itself"),
              std::string::npos);
}

TEST(MeshLoading, NonManifoldAndDuplicateFacesKeepTheFilesVertices) {
    test::TempDir dir;
    // Three triangles on one edge, and one face listed twice: the vertex list
    // is the file's, so a per-vertex density file still fits.
    const std::string off = dir.file("nm.off", "OFF\n5 4 0\n0 0 0\n1 0 0\n0 1 0\n0 -1 0\n0 0 1\n"
                                               "3 0 1 2\n3 1 0 3\n3 0 1 4\n3 0 1 4\n");
    LoadedMesh m = load_mesh(off, dir.file("d.txt", "1 2 3 4 5\n"));
    EXPECT_EQ(m.mesh.vertex_count(), 5);
    EXPECT_EQ(m.mesh.triangle_count(), 4);
    EXPECT_EQ(m.mesh.density[4], 5.0);
    EXPECT_EQ(analyze_topology(m.mesh).non_manifold_edges, 1);
    EXPECT_EQ(analyze_topology(m.mesh).duplicate_triangles, 1);
}

TEST(MeshLoading, DensityFromATextFile) {
    test::TempDir dir;
    std::string off = dir.file("t.off", kTetra);
    std::string density = dir.file("d.txt", "1 2\n3 4\n");
    LoadedMesh m = load_mesh(off, density);
    EXPECT_EQ(m.mesh.density[3], 4.0);
    EXPECT_NE(error_of(off, dir.file("short.txt", "1 2 3")).find("has 3 density values"), std::string::npos);
    EXPECT_NE(error_of(off, dir.file("long.txt", "1 2 3 4 5")).find("more density values"), std::string::npos);
    EXPECT_NE(error_of(off, dir.file("neg.txt", "1 2 -3 4")).find("not a positive"), std::string::npos);
    EXPECT_NE(error_of(off, dir.file("nan.txt", "1 nan 3 4")).find("not a positive"), std::string::npos);
    EXPECT_NE(error_of(off, dir.file("word.txt", "1 two 3 4")).find("'two' is not a number"), std::string::npos);
}

TEST(MeshLoading, BadFilesGiveOneLineNamingTheFileAndReason) {
    test::TempDir dir;
    for (const test::BadFile& c : test::bad_files()) {
        if (c.reason.empty()) continue;
        std::string path = dir.file(c.name, c.contents);
        std::string message = error_of(path);
        EXPECT_EQ(message.rfind(path + ": ", 0), 0u) << c.name << ": " << message;
        EXPECT_NE(message.find(c.reason), std::string::npos) << c.name << ": " << message;
        EXPECT_EQ(message.find('\n'), std::string::npos) << c.name << ": " << message;
    }
    EXPECT_NE(error_of(dir.path("missing.off")).find("no such file"), std::string::npos);
    std::filesystem::create_directory(dir.path("folder.off"));
    EXPECT_NE(error_of(dir.path("folder.off")).find("is a directory"), std::string::npos);
}

TEST(MeshLoading, ReportsDegenerateNonManifoldBoundaryAndComponents) {
    test::TempDir dir;
    // Three triangles on one edge (non-manifold), one degenerate triangle,
    // and a separate triangle: all loaded, counted, not fatal.
    std::string off = dir.file("odd.off",
                               "OFF\n9 5 0\n0 0 0\n1 0 0\n0 1 0\n0 -1 0\n0 0 1\n5 5 5\n6 5 5\n5 6 5\n7 5 5\n"
                               "3 0 1 2\n3 1 0 3\n3 0 1 4\n3 5 6 7\n3 5 6 8\n");
    LoadedMesh m = load_mesh(off);
    EXPECT_EQ(analyze_topology(m.mesh).non_manifold_edges, 1);
    EXPECT_EQ(analyze_topology(m.mesh).degenerate_triangles, 1);
    EXPECT_EQ(analyze_topology(m.mesh).components, 2);
    EXPECT_GT(analyze_topology(m.mesh).boundary_edges, 0);
    EXPECT_EQ(m.mesh.triangle_count(), 5);
}

}  // namespace
}  // namespace ccbn
