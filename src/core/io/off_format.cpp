// OFF: a keyword ([ST][C][N]OFF), the counts "V F E" (on the keyword's line
// or the next), V vertex lines "x y z [extras]", F face lines "k i_1 .. i_k
// [colour]". '#' starts a comment. Extras after the coordinates (normals,
// colours, texture coordinates of the variants) and after a face's indices
// (its colour) must be numbers; nothing may follow the last face.
#include <cstdint>

#include "io/input_file.h"
#include "io/mesh_formats.h"
#include "io/soup_checks.h"
#include "io/text_lines.h"
#include "util/errors.h"

namespace ccbn {
namespace {

// The fewest bytes a vertex line ("0 0 0\n") and a face line ("3 0 1 2\n") take.
constexpr size_t kMinVertexBytes = 6;
constexpr size_t kMinFaceBytes = 8;

void check_keyword(std::string_view keyword, LineTokens& rest, const std::string& path) {
    if (keyword.size() < 3 || keyword.substr(keyword.size() - 3) != "OFF")
        throw InputError(path, "not an OFF file (the header does not start with OFF)");
    for (char c : keyword.substr(0, keyword.size() - 3)) {
        if (c == '4' || c == 'n')
            throw InputError(path, "'" + std::string(keyword) + "': only three-dimensional OFF files are supported");
        if (c != 'S' && c != 'T' && c != 'C' && c != 'N')
            throw InputError(path, "unknown OFF variant '" + std::string(keyword) + "'");
    }
    LineTokens peek = rest;
    if (peek.next() == "BINARY") throw InputError(path, "binary OFF files are not supported (write it as text)");
}

void check_numbers(LineTokens& tokens, const std::string& path, int line, const char* what) {
    for (std::string_view token = tokens.next(); !token.empty(); token = tokens.next())
        if (!parse_real(token))
            throw InputError(path, line_prefix(line) + what + ": '" + std::string(token) + "' is not a number");
}

struct Counts {
    std::int64_t vertices = 0, faces = 0;
};

Counts read_counts(TextLines& lines, LineTokens& after_keyword, const std::string& path) {
    std::string_view line;
    LineTokens tokens = after_keyword;
    if (tokens.at_end()) {
        if (!lines.next(line)) throw InputError(path, "the OFF header has no vertex and face counts");
        tokens = LineTokens(line);
    }
    const std::string where = path + ": " + line_prefix(lines.line_number());
    const auto vertices = parse_integer(tokens.next()), faces = parse_integer(tokens.next());
    if (!vertices || !faces) throw InputError(where + "the OFF header has no vertex and face counts");
    const std::string_view edges = tokens.next();
    if ((!edges.empty() && !parse_integer(edges)) || !tokens.at_end())
        throw InputError(where + "the OFF counts line holds more than 'vertices faces edges'");
    return {*vertices, *faces};
}

}  // namespace

PolygonSoup read_off(std::string_view text, const std::string& path) {
    text = without_byte_order_mark(text);
    TextLines lines(text, '#');
    std::string_view line;
    if (!lines.next(line)) throw InputError(path, "the file is empty");
    LineTokens header(line);
    const std::string_view keyword = header.next();
    check_keyword(keyword, header, path);
    const Counts counts = read_counts(lines, header, path);
    const std::string header_where = path + ": " + line_prefix(lines.line_number());
    const int vertex_count = checked_count(counts.vertices, "vertices", text.size(), kMinVertexBytes, header_where);
    const int face_count = checked_count(counts.faces, "faces", text.size() - kMinVertexBytes * vertex_count,
                                         kMinFaceBytes, header_where);

    PolygonSoup soup;
    soup.positions.resize(vertex_count);
    for (int v = 0; v < vertex_count; ++v) {
        if (!lines.next(line))
            throw InputError(path, "the file ends after " + std::to_string(v) + " of the " +
                                       std::to_string(vertex_count) + " vertices its header announces");
        auto where = [&] { return path + ": " + line_prefix(lines.line_number()) + "vertex " + std::to_string(v) + ": "; };
        LineTokens tokens(line);
        for (int axis = 0; axis < 3; ++axis) soup.positions[v][axis] = parse_coordinate(tokens.next(), where);
        check_numbers(tokens, path, lines.line_number(), "vertex extras");
    }
    soup.corners.reserve(3 * static_cast<size_t>(face_count));
    soup.face_start.reserve(static_cast<size_t>(face_count) + 1);
    for (int f = 0; f < face_count; ++f) {
        if (!lines.next(line))
            throw InputError(path, "the file ends after " + std::to_string(f) + " of the " + std::to_string(face_count) +
                                       " faces its header announces");
        auto where = [&] { return path + ": " + line_prefix(lines.line_number()) + "face " + std::to_string(f) + ": "; };
        LineTokens tokens(line);
        const std::string_view count_token = tokens.next();
        const std::optional<std::int64_t> corners = parse_integer(count_token);
        if (!corners) throw InputError(where() + "'" + std::string(count_token) + "' is not a corner count");
        if (*corners < 3)
            throw InputError(where() + "has " + std::to_string(*corners) + " corners (a face needs at least 3)");
        for (std::int64_t k = 0; k < *corners; ++k)
            soup.corners.push_back(parse_vertex_index(tokens.next(), vertex_count, where));
        check_numbers(tokens, path, lines.line_number(), "face colour");
        soup.end_face();
    }
    if (lines.next(line))
        throw InputError(path, line_prefix(lines.line_number()) + "more lines after the " + std::to_string(face_count) +
                                   " faces the header announces");
    return soup;
}

}  // namespace ccbn
