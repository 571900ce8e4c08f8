// OBJ: "v x y z [w | r g b]" vertices and "f a b c ..." faces, where each
// corner is "i", "i/t", "i//n" or "i/t/n" and a negative i counts back from
// the last vertex so far. Texture coordinates, normals, groups, materials,
// smoothing groups, lines and points carry no surface and are skipped;
// free-form geometry is refused, since skipping it would drop surface.
#include <algorithm>
#include <cstdint>

#include "io/input_file.h"
#include "io/mesh_formats.h"
#include "io/soup_checks.h"
#include "io/text_lines.h"
#include "util/errors.h"

namespace ccbn {
namespace {

constexpr std::string_view kSkipped[] = {"vt", "vn", "g", "o", "s", "usemtl", "mtllib", "l", "p", "mg",
                                         "bevel", "c_interp", "d_interp", "lod", "maplib", "usemap",
                                         "shadow_obj", "trace_obj", "ctech", "stech"};
constexpr std::string_view kFreeForm[] = {"vp", "cstype", "deg", "bmat", "step", "curv", "curv2", "surf",
                                          "parm", "trim", "hole", "scrv", "sp", "end", "con"};

bool listed(std::string_view keyword, const std::string_view* list, size_t size) {
    return std::find(list, list + size, keyword) != list + size;
}

struct PendingIndex {
    size_t corner;  ///< into soup.corners
    int line;
    std::int64_t index;  ///< as written (1-based)
};

}  // namespace

PolygonSoup read_obj(std::string_view text, const std::string& path) {
    text = without_byte_order_mark(text);
    TextLines lines(text, '#');
    PolygonSoup soup;
    std::vector<PendingIndex> forward;  // indices beyond the vertices read so far
    std::string_view line;
    while (lines.next(line)) {
        LineTokens tokens(line);
        const std::string_view keyword = tokens.next();
        auto where = [&] { return path + ": " + line_prefix(lines.line_number()); };
        if (keyword == "v") {
            auto at = [&] { return where() + "vertex " + std::to_string(soup.positions.size() + 1) + ": "; };
            Vec3 p;
            for (int axis = 0; axis < 3; ++axis) p[axis] = parse_coordinate(tokens.next(), at);
            for (std::string_view extra = tokens.next(); !extra.empty(); extra = tokens.next())
                if (!parse_real(extra)) throw InputError(at() + "'" + std::string(extra) + "' is not a number");
            soup.positions.push_back(p);
        } else if (keyword == "f") {
            int corners = 0;
            for (std::string_view corner = tokens.next(); !corner.empty(); corner = tokens.next(), ++corners) {
                const std::string_view index_token = corner.substr(0, corner.find('/'));
                const std::optional<std::int64_t> index = parse_integer(index_token);
                if (!index) throw InputError(where() + "'" + std::string(corner) + "' is not a face corner");
                if (*index == 0) throw InputError(where() + "vertex index 0 (OBJ indices start at 1)");
                const std::int64_t count = static_cast<std::int64_t>(soup.positions.size());
                const std::int64_t resolved = *index < 0 ? count + *index : *index - 1;
                if (resolved < 0)
                    throw InputError(where() + "relative index " + std::to_string(*index) + " reaches before the first vertex");
                if (resolved >= count) forward.push_back({soup.corners.size(), lines.line_number(), *index});
                soup.corners.push_back(resolved > INT32_MAX ? -1 : static_cast<int>(resolved));
            }
            if (corners < 3)
                throw InputError(where() + "a face with " + std::to_string(corners) + " corners (a face needs at least 3)");
            soup.end_face();
        } else if (listed(keyword, kFreeForm, std::size(kFreeForm))) {
            throw InputError(where() + "free-form geometry ('" + std::string(keyword) + "') is not supported");
        } else if (!listed(keyword, kSkipped, std::size(kSkipped))) {
            throw InputError(where() + "unknown OBJ statement '" + std::string(keyword) + "'");
        }
    }
    for (const PendingIndex& p : forward)
        if (p.index > static_cast<std::int64_t>(soup.positions.size()))
            throw InputError(path, line_prefix(p.line) + "refers to vertex " + std::to_string(p.index) +
                                       " but the file has " + std::to_string(soup.positions.size()) + " vertices");
    if (soup.positions.size() > static_cast<size_t>(INT32_MAX))
        throw InputError(path, "more vertices than ccbn can index (2^31 - 1)");
    return soup;
}

}  // namespace ccbn
