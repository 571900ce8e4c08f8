// Mesh input: the formats, the density sources, and every bad-input reason.
#include <gtest/gtest.h>

#include <filesystem>

#include "mesh/mesh_loader.h"
#include "temp_dir.h"
#include "util/errors.h"

namespace ccbn {
namespace {

const std::string kTetra = "OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n";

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
    EXPECT_EQ(m.topology.boundary_edges, 0);
    EXPECT_EQ(m.topology.components, 1);
    for (double rho : m.mesh.density) EXPECT_EQ(rho, 1.0);
}

TEST(MeshLoading, ReadsAndCountsTheSharedMeshes) {
    const std::string dir = CCBN_SHARED_MESHES_DIR;
    if (!std::filesystem::exists(dir + "/mushroom.off")) GTEST_SKIP() << "shared meshes not present";
    LoadedMesh mushroom = load_mesh(dir + "/mushroom.off");
    EXPECT_EQ(mushroom.mesh.triangle_count(), 4608);
    EXPECT_EQ(mushroom.topology.boundary_edges, 64);
    LoadedMesh eight = load_mesh(dir + "/eight.off");
    EXPECT_EQ(eight.topology.boundary_edges, 0);
    // Closed triangle mesh: V - E + F = V - F/2 = 2 - 2 genus, genus 2.
    EXPECT_EQ(eight.mesh.vertex_count() - eight.mesh.triangle_count() / 2, -2);
}

TEST(MeshLoading, ReadsObjPlyAndStlAndTriangulatesPolygons) {
    test::TempDir dir;
    std::string obj = dir.file("quad.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\n");
    LoadedMesh q = load_mesh(obj);
    EXPECT_EQ(q.mesh.triangle_count(), 2);
    EXPECT_EQ(q.polygons_triangulated, 1);
    EXPECT_NEAR(surface_area(q.mesh), 1.0, 1e-15);

    std::string ply = dir.file("tri.ply",
                               "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                               "property float z\nproperty float density\nelement face 1\n"
                               "property list uchar int vertex_indices\nend_header\n0 0 0 1\n1 0 0 2\n0 1 0 3\n3 0 1 2\n");
    LoadedMesh p = load_mesh(ply);
    ASSERT_EQ(p.mesh.vertex_count(), 3);
    EXPECT_EQ(p.mesh.density[0], 1.0);
    EXPECT_EQ(p.mesh.density[2], 3.0);
    EXPECT_NEAR(density_integral(p.mesh), 0.5 * 2.0, 1e-12);  // area 1/2, mean density 2

    std::string stl = dir.file("tri.stl",
                               "solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 2 0 0\nvertex 0 2 0\n"
                               "endloop\nendfacet\nendsolid t\n");
    EXPECT_NEAR(surface_area(load_mesh(stl).mesh), 2.0, 1e-12);
}

TEST(MeshLoading, DensityFromATextFile) {
    test::TempDir dir;
    std::string off = dir.file("t.off", kTetra);
    std::string density = dir.file("d.txt", "1 2\n3 4\n");
    LoadedMesh m = load_mesh(off, density);
    EXPECT_EQ(m.mesh.density[3], 4.0);
    EXPECT_NE(error_of(off, dir.file("short.txt", "1 2 3")).find("has 3 density values"), std::string::npos);
    EXPECT_NE(error_of(off, dir.file("neg.txt", "1 2 -3 4")).find("not a positive"), std::string::npos);
    EXPECT_NE(error_of(off, dir.file("nan.txt", "1 nan 3 4")).find("not a positive"), std::string::npos);
}

TEST(MeshLoading, BadFilesGiveOneLineNamingTheFileAndReason) {
    test::TempDir dir;
    struct Case {
        std::string name, contents, reason;
    };
    std::vector<Case> cases = {
        {"empty.off", "", "empty"},
        {"nofaces.off", "OFF\n3 0 0\n0 0 0\n1 0 0\n0 1 0\n", "no faces"},
        {"nan.off", "OFF\n3 1 0\n0 0 0\nnan 0 0\n0 1 0\n3 0 1 2\n", "non-finite"},
        {"inf.off", "OFF\n3 1 0\n0 0 0\n1 inf 0\n0 1 0\n3 0 1 2\n", "non-finite"},
        {"range.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n", "refers to vertex 7"},
        {"short.off", "OFF\n3 2 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n", "ends early"},
        {"flat.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n2 0 0\n3 0 1 2\n", "zero total area"},
        {"garbage.off", "hello world\n", "not an OFF file"},
        {"mesh.xyz", "1 2 3\n", "unknown mesh format"},
        {"bad.ply", "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
                    "property float density\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n"
                    "0 0 0 1\n1 0 0 0\n0 1 0 1\n3 0 1 2\n", "not a positive"},
    };
    for (const Case& c : cases) {
        std::string path = dir.file(c.name, c.contents);
        std::string message = error_of(path);
        EXPECT_NE(message.find(path), std::string::npos) << c.name << ": " << message;
        EXPECT_NE(message.find(c.reason), std::string::npos) << c.name << ": " << message;
        EXPECT_EQ(message.find('\n'), std::string::npos) << c.name << ": " << message;
    }
    std::string missing = dir.path("missing.off");
    EXPECT_NE(error_of(missing).find("cannot open"), std::string::npos);
}

TEST(MeshLoading, ReportsDegenerateNonManifoldBoundaryAndComponents) {
    test::TempDir dir;
    // Three triangles on one edge (non-manifold), one degenerate triangle,
    // and a separate triangle: all loaded, counted, not fatal.
    std::string off = dir.file("odd.off",
                               "OFF\n9 5 0\n0 0 0\n1 0 0\n0 1 0\n0 -1 0\n0 0 1\n5 5 5\n6 5 5\n5 6 5\n7 5 5\n"
                               "3 0 1 2\n3 1 0 3\n3 0 1 4\n3 5 6 7\n3 5 6 8\n");
    LoadedMesh m = load_mesh(off);
    EXPECT_EQ(m.topology.non_manifold_edges, 1);
    EXPECT_EQ(m.topology.degenerate_triangles, 1);
    EXPECT_EQ(m.topology.components, 2);
    EXPECT_GT(m.topology.boundary_edges, 0);
    EXPECT_EQ(m.mesh.triangle_count(), 5);
}

}  // namespace
}  // namespace ccbn
