// Point set files: PLY of any scalar type and encoding, and text lines.
#include <gtest/gtest.h>

#include <cstring>

#include "io/point_set_io.h"
#include "temp_dir.h"
#include "util/output_files.h"
#include "util/errors.h"

namespace ccbn {
namespace {

template <class T>
void append(std::string& bytes, T value, bool big_endian = false) {
    char raw[sizeof(T)];
    std::memcpy(raw, &value, sizeof(T));
    if (big_endian) std::reverse(raw, raw + sizeof(T));
    bytes.append(raw, sizeof(T));
}

TEST(PointSetIo, ReadsTextWithAndWithoutWeights) {
    test::TempDir dir;
    PointSet a = read_point_set(dir.file("a.xyz", "# comment\n0 1 2\n3 4 5\n"));
    ASSERT_EQ(a.points.size(), 2u);
    EXPECT_FALSE(a.has_weights);
    EXPECT_EQ(a.points[1], Vec3(3, 4, 5));
    PointSet b = read_point_set(dir.file("b.txt", "0 1 2 0.5\n3 4 5 -0.25\n"));
    EXPECT_TRUE(b.has_weights);
    EXPECT_EQ(b.weights[1], -0.25);
}

TEST(PointSetIo, ReadsBinaryPlyInBothByteOrders) {
    test::TempDir dir;
    for (bool big : {false, true}) {
        std::string bytes = std::string("ply\nformat ") + (big ? "binary_big_endian" : "binary_little_endian") +
                            " 1.0\nelement vertex 2\nproperty double x\nproperty double y\nproperty double z\n"
                            "property float weight\nend_header\n";
        for (int i = 0; i < 2; ++i) {
            append<double>(bytes, 0.1 + i, big);
            append<double>(bytes, 0.2 + i, big);
            append<double>(bytes, 0.3 + i, big);
            append<float>(bytes, 0.5f * (i + 1), big);
        }
        PointSet set = read_point_set(dir.file(big ? "big.ply" : "little.ply", bytes));
        ASSERT_EQ(set.points.size(), 2u);
        EXPECT_EQ(set.points[1], Vec3(1.1, 1.2, 1.3));
        EXPECT_EQ(set.weights[1], 1.0);
        EXPECT_TRUE(set.has_weights);
    }
}

TEST(PointSetIo, BadPointFilesNameTheReason) {
    test::TempDir dir;
    auto error_of = [](const std::string& path) -> std::string {
        try {
            read_point_set(path);
        } catch (const InputError& e) {
            return e.what();
        }
        return "";
    };
    EXPECT_NE(error_of(dir.file("e.xyz", "")).find("empty"), std::string::npos);
    EXPECT_NE(error_of(dir.file("n.xyz", "0 0 nan\n")).find("non-finite"), std::string::npos);
    EXPECT_NE(error_of(dir.file("w.xyz", "0 0\n")).find("expected"), std::string::npos);
    EXPECT_NE(error_of(dir.file("t.ply", "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\n"
                                         "property float y\nproperty float z\nend_header\n0 0 0\n")).find("truncated"),
              std::string::npos);
    EXPECT_NE(error_of(dir.path("none.ply")).find("no such file"), std::string::npos);
}

TEST(AtomicFile, FailedWriteLeavesNoFile) {
    test::TempDir dir;
    std::string path = dir.path("out.txt");
    EXPECT_THROW(write_file_atomically(path, [](std::ostream&) { throw std::runtime_error("boom"); }), std::runtime_error);
    EXPECT_FALSE(std::filesystem::exists(path));
    write_file_atomically(path, [](std::ostream& out) { out << "ok"; });
    std::ifstream in(path);
    std::string text;
    in >> text;
    EXPECT_EQ(text, "ok");
    EXPECT_THROW(write_file_atomically(dir.path("no/such/dir/x.txt"), [](std::ostream& o) { o << 1; }), OutputError);
}

}  // namespace
}  // namespace ccbn
