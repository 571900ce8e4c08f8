// STL: binary (an 80-byte header, a triangle count, 50 bytes a triangle of
// float32 normal and corners) or ascii ("solid", facets of "outer loop",
// three "vertex x y z", "endloop", "endfacet", then "endsolid"). STL lists
// every corner of every facet: equal coordinates become one vertex, so the
// soup has the surface's topology.
#include <cstdint>
#include <cstring>

#include "io/input_file.h"
#include "io/mesh_formats.h"
#include "io/soup_checks.h"
#include "io/text_lines.h"
#include "mesh/mesh_topology.h"
#include "util/errors.h"

namespace ccbn {
namespace {

constexpr size_t kBinaryHeader = 84;
constexpr size_t kBinaryTriangle = 50;

/// Corners in, one vertex per distinct position out (first occurrence order).
class CornerMerger {
public:
    explicit CornerMerger(PolygonSoup& soup) : soup_(soup) {}
    void add(const Vec3& p) {
        corners_.push_back(p);
        soup_.corners.push_back(static_cast<int>(soup_.corners.size()));
    }
    /// Replaces the corner list by indices of the distinct positions.
    void merge() {
        int distinct = 0;
        const std::vector<int> id = equal_position_classes(corners_, distinct);
        soup_.positions.resize(distinct);
        for (size_t k = 0; k < corners_.size(); ++k) soup_.positions[id[k]] = corners_[k];
        soup_.corners = id;
    }

private:
    PolygonSoup& soup_;
    std::vector<Vec3> corners_;
};

bool looks_binary(std::string_view bytes) {
    if (bytes.size() < kBinaryHeader) return false;
    std::uint32_t count = 0;
    std::memcpy(&count, bytes.data() + 80, 4);
    return bytes.size() == kBinaryHeader + kBinaryTriangle * static_cast<size_t>(count);
}

PolygonSoup read_binary_stl(std::string_view bytes, const std::string& path) {
    std::uint32_t count = 0;
    std::memcpy(&count, bytes.data() + 80, 4);
    PolygonSoup soup;
    CornerMerger merger(soup);
    soup.corners.reserve(3 * static_cast<size_t>(count));
    for (std::uint32_t t = 0; t < count; ++t) {
        const char* record = bytes.data() + kBinaryHeader + kBinaryTriangle * t;
        for (int k = 0; k < 3; ++k) {
            float xyz[3];
            std::memcpy(xyz, record + 12 + 12 * k, 12);
            const Vec3 p(xyz[0], xyz[1], xyz[2]);
            if (!p.allFinite())
                throw InputError(path, "facet " + std::to_string(t) + ": a coordinate is not a finite number");
            merger.add(p);
        }
        soup.end_face();
    }
    merger.merge();
    return soup;
}

class AsciiStl {
public:
    AsciiStl(std::string_view text, const std::string& path) : lines_(text, '\0'), path_(path) {}

    PolygonSoup read() {
        PolygonSoup soup;
        CornerMerger merger(soup);
        expect_line("solid");
        for (int facet = 0;; ++facet) {
            LineTokens tokens = next_line("facet " + std::to_string(facet));
            const std::string_view keyword = tokens.next();
            if (keyword == "endsolid") break;
            if (keyword != "facet") fail("expected 'facet' or 'endsolid', found '" + std::string(keyword) + "'");
            expect_line("outer", "loop");
            for (int k = 0; k < 3; ++k) {
                LineTokens vertex = next_line("facet " + std::to_string(facet));
                if (vertex.next() != "vertex") fail("facet " + std::to_string(facet) + " has fewer than three vertices");
                auto where = [&] { return path_ + ": " + line_prefix(lines_.line_number()) + "vertex: "; };
                Vec3 p;
                for (int axis = 0; axis < 3; ++axis) p[axis] = parse_coordinate(vertex.next(), where);
                if (!vertex.at_end()) fail("more than three coordinates");
                merger.add(p);
            }
            expect_line("endloop");
            expect_line("endfacet");
            soup.end_face();
        }
        std::string_view line;
        if (lines_.next(line)) {
            if (LineTokens(line).next() == "solid") fail("several solids in one file are not supported");
            fail("content after 'endsolid'");
        }
        merger.merge();
        return soup;
    }

private:
    [[noreturn]] void fail(const std::string& reason) const {
        throw InputError(path_, line_prefix(lines_.line_number()) + reason);
    }
    LineTokens next_line(const std::string& inside) {
        std::string_view line;
        if (!lines_.next(line)) throw InputError(path_, "the file ends inside " + inside + " (truncated)");
        return LineTokens(line);
    }
    void expect_line(const char* first, const char* second = nullptr) {
        LineTokens tokens = next_line(std::string("the solid, before '") + first + "'");
        if (tokens.next() != first || (second && tokens.next() != second))
            fail(std::string("expected '") + first + (second ? std::string(" ") + second : "") + "'");
    }

    TextLines lines_;
    const std::string& path_;
};

}  // namespace

PolygonSoup read_stl(std::string_view bytes, const std::string& path) {
    if (looks_binary(bytes)) return read_binary_stl(bytes, path);
    const std::string_view text = without_byte_order_mark(bytes);
    LineTokens first(text.substr(0, text.find('\n')));
    if (first.next() != "solid") {
        if (bytes.size() >= kBinaryHeader) {
            std::uint32_t count = 0;
            std::memcpy(&count, bytes.data() + 80, 4);
            throw InputError(path, "binary STL announces " + std::to_string(count) + " triangles (" +
                                       std::to_string(kBinaryHeader + kBinaryTriangle * size_t(count)) +
                                       " bytes) but the file has " + std::to_string(bytes.size()) + " bytes");
        }
        throw InputError(path, "not an STL file (too short for binary, and no 'solid' line)");
    }
    return AsciiStl(text, path).read();
}

}  // namespace ccbn
