#pragma once
// Mesh files a user may feed ccbn that are broken, each with the words its
// one-line error must contain. Shared by the loader's unit tests and the
// command line's (which also check the exit code and that nothing is written).
#include <algorithm>
#include <array>
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

namespace ccbn::test {

inline const std::string kStlFacet =
    "facet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\nendloop\nendfacet\n";

template <class T>
inline void append(std::string& bytes, T value, bool big_endian = false) {
    char raw[sizeof(T)];
    std::memcpy(raw, &value, sizeof(T));
    if (big_endian) std::reverse(raw, raw + sizeof(T));
    bytes.append(raw, sizeof(T));
}

/// A binary STL of `triangles`, each given by 9 floats.
inline std::string binary_stl(const std::vector<std::array<float, 9>>& triangles) {
    std::string bytes(80, ' ');
    append<std::uint32_t>(bytes, static_cast<std::uint32_t>(triangles.size()));
    for (const auto& t : triangles) {
        for (int k = 0; k < 3; ++k) append<float>(bytes, 0.0f);  // normal
        for (float v : t) append<float>(bytes, v);
        append<std::uint16_t>(bytes, 0);
    }
    return bytes;
}

struct BadFile {
    std::string name, contents, reason;
};

inline std::vector<BadFile> bad_files() {
    const std::string ply_vertices = "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n";
    std::string truncated_binary_ply = "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\n"
                                       "property float y\nproperty float z\nend_header\n";
    for (int k = 0; k < 7; ++k) append<float>(truncated_binary_ply, 1.0f);
    std::string nan_stl = binary_stl({{{0, 0, 0, 1, 0, 0, 0, 1, 0}}});
    std::memcpy(&nan_stl[84 + 12 + 4], "\x00\x00\xc0\x7f", 4);  // a quiet NaN for y of the first corner
    std::string short_stl = binary_stl({{{0, 0, 0, 1, 0, 0, 0, 1, 0}}, {{0, 0, 0, 1, 0, 0, 0, 1, 0}}});
    short_stl.resize(short_stl.size() - 30);
    return {
        // every format
        {"empty.off", "", "the file is empty"},
        {"blank.obj", "\n  \n", "the file is empty"},
        {"mesh.xyz", "1 2 3\n", "unknown mesh format"},
        // OFF
        {"nofaces.off", "OFF\n3 0 0\n0 0 0\n1 0 0\n0 1 0\n", "no faces"},
        {"nan.off", "OFF\n3 1 0\n0 0 0\nnan 0 0\n0 1 0\n3 0 1 2\n", "line 4: vertex 1: coordinate 'nan' is not a finite number"},
        {"inf.off", "OFF\n3 1 0\n0 0 0\n1 inf 0\n0 1 0\n3 0 1 2\n", "'inf' is not a finite number"},
        {"overflow.off", "OFF\n3 1 0\n0 0 0\n1e400 0 0\n0 1 0\n3 0 1 2\n", "'1e400' is not a finite number"},
        {"huge.off", "OFF\n3 1 0\n0 0 0\n1e308 0 0\n0 1 0\n3 0 1 2\n", "coordinate 1e+308 is beyond"},
        {"tiny.off", "OFF\n3 1 0\n0 0 0\n1e-80 0 0\n0 1e-80 0\n3 0 1 2\n", "extent"},
        {"word.off", "OFF\n3 1 0\n0 0 0\n1 zero 0\n0 1 0\n3 0 1 2\n", "'zero' is not a number"},
        {"twocoords.off", "OFF\n3 1 0\n0 0 0\n1 0\n0 1 0\n3 0 1 2\n", "fewer than three coordinates"},
        {"range.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n", "face 0: refers to vertex 7 but the file has 3 vertices"},
        {"negindex.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 -1 2\n", "refers to vertex -1"},
        {"floatindex.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2.0\n", "'2.0' is not a vertex index"},
        {"twocorners.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n2 0 1\n", "has 2 corners"},
        {"fewcorners.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n4 0 1 2\n", "fewer vertex indices"},
        {"short.off", "OFF\n3 2 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n", "ends after 1 of the 2 faces"},
        {"shortcoff.off", "COFF\n3 2 0\n0 0 0 1 1 1 1\n1 0 0 1 1 1 1\n0 1 0 1 1 1 1\n3 0 1 2\n", "ends after 1 of the 2 faces"},
        {"extra.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n3 0 2 1\n", "line 7: more lines after the 1 faces"},
        {"billions.off", "OFF\n2000000000 1 0\n0 0 0\n", "announces 2000000000 vertices but the file holds only"},
        {"toomany.off", "OFF\n30000000000 1 0\n0 0 0\n", "more than ccbn can index"},
        {"negative.off", "OFF\n-3 1 0\n0 0 0\n", "negative vertices count"},
        {"nocounts.off", "OFF\n", "no vertex and face counts"},
        {"garbage.off", "hello world\n", "not an OFF file"},
        {"fouroff.off", "4OFF\n3 1 0\n", "only three-dimensional"},
        {"binary.off", "OFF BINARY\n", "binary OFF"},
        {"flat.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n2 0 0\n3 0 1 2\n", "zero total area"},
        // OBJ
        {"zero.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n", "line 4: vertex index 0"},
        {"range.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n", "line 4: refers to vertex 9 but the file has 3 vertices"},
        {"relative.obj", "v 0 0 0\nv 1 0 0\nf 1 2 -3\n", "reaches before the first vertex"},
        {"two.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2\n", "a face with 2 corners"},
        {"nan.obj", "v 0 0 0\nv nan 0 0\nv 0 1 0\nf 1 2 3\n", "line 2: vertex 2: coordinate 'nan' is not a finite number"},
        {"unknown.obj", "v 0 0 0\nq 1 2\n", "unknown OBJ statement 'q'"},
        {"curve.obj", "v 0 0 0\ncstype bspline\n", "free-form geometry"},
        {"letters.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf a b c\n", "'a' is not a face corner"},
        // PLY
        {"half.ply", ply_vertices + "element face 1\nproperty list uchar int vertex_indices\nend_header\n0.0 0.0 0.0\n1.0 0.0 0.0\n",
         "element vertex 2: the file ends here (2 of 3 rows)"},
        {"halfshort.ply", ply_vertices + "element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n",
         "element vertex: the header announces 3 rows but the file holds only 12 bytes of data (truncated"},
        {"nan.ply", ply_vertices + "element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 nan 0\n0 1 0\n3 0 1 2\n",
         "element vertex 1: property y is not a finite number"},
        {"billions.ply", "ply\nformat ascii 1.0\nelement vertex 4000000000\nproperty float x\nproperty float y\nproperty float z\n"
                         "end_header\n0 0 0\n", "announces 4000000000 rows but the file holds only"},
        {"negative.ply", "ply\nformat ascii 1.0\nelement vertex -3\nend_header\n", "negative count"},
        {"floatindex.ply", ply_vertices + "element face 1\nproperty list uchar float vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n",
         "vertex indices must be integers"},
        {"range.ply", ply_vertices + "element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 5\n",
         "element face 0: refers to vertex 5"},
        {"extra.ply", ply_vertices + "element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n",
         "more values than the element's properties"},
        {"after.ply", ply_vertices + "element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n3 0 2 1\n",
         "data after the last element"},
        {"noface.ply", ply_vertices + "end_header\n0 0 0\n1 0 0\n0 1 0\n", "no face element"},
        {"noz.ply", "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nelement face 1\n"
                    "property list uchar int vertex_indices\nend_header\n0 0\n1 0\n0 1\n3 0 1 2\n", "property z is missing"},
        {"type.ply", "ply\nformat ascii 1.0\nelement vertex 3\nproperty quad x\nend_header\n", "unknown property type 'quad'"},
        {"noend.ply", "ply\nformat ascii 1.0\nelement vertex 3\n", "no end_header"},
        {"notply.ply", "hello\n", "not a PLY file"},
        {"truncated_binary.ply", truncated_binary_ply, "the header announces 3 rows but the file holds only 28 bytes"},
        {"uchar.ply", ply_vertices + "element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n300 0 1 2\n",
         "'300' is not a uint8"},
        // STL
        {"cut.stl", "solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\n", "the file ends inside facet 0"},
        {"nan.stl", "solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 nan 0\nvertex 0 1 0\nendloop\nendfacet\nendsolid t\n",
         "line 5: vertex: coordinate 'nan' is not a finite number"},
        {"noend.stl", "solid t\n" + kStlFacet, "the file ends inside facet 1"},
        {"fourvertex.stl", "solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\nvertex 1 1 0\n"
                           "endloop\nendfacet\nendsolid t\n", "expected 'endloop'"},
        {"nanbinary.stl", nan_stl, "facet 0: a coordinate is not a finite number"},
        {"shortbinary.stl", short_stl, "binary STL announces 2 triangles"},
    };
}


}  // namespace ccbn::test
