#include "mesh/off_header_fix.h"

#include <cmath>
#include <cstdlib>
#include <sstream>
#include <vector>

#include "util/errors.h"

namespace ccbn {
namespace {

std::vector<std::string> meaningful_lines(const std::string& text) {
    std::vector<std::string> lines;
    std::istringstream in(text);
    std::string line;
    while (std::getline(in, line)) {
        size_t start = line.find_first_not_of(" \t\r");
        if (start == std::string::npos || line[start] == '#') continue;
        size_t hash = line.find('#', start);
        std::string kept = line.substr(start, hash == std::string::npos ? std::string::npos : hash - start);
        size_t end = kept.find_last_not_of(" \t\r");
        lines.push_back(kept.substr(0, end + 1));
    }
    return lines;
}

void check_vertices(const std::vector<std::string>& lines, size_t first, long vertices, const std::string& path) {
    for (long v = 0; v < vertices; ++v) {
        const char* cursor = lines[first + v].c_str();
        for (int axis = 0; axis < 3; ++axis) {
            char* end = nullptr;
            double value = std::strtod(cursor, &end);
            if (end == cursor)
                throw InputError(path, "vertex " + std::to_string(v) + " has fewer than three coordinates");
            if (!std::isfinite(value))
                throw InputError(path, "vertex " + std::to_string(v) + " has a non-finite coordinate");
            cursor = end;
        }
    }
}

void check_faces(const std::vector<std::string>& lines, size_t first_face_line, long vertices, long faces,
                 const std::string& path) {
    if (lines.size() < first_face_line + static_cast<size_t>(faces))
        throw InputError(path, "the header announces " + std::to_string(faces) + " faces but the file ends early");
    for (long f = 0; f < faces; ++f) {
        std::istringstream in(lines[first_face_line + f]);
        long corners = 0;
        if (!(in >> corners) || corners < 3)
            throw InputError(path, "face " + std::to_string(f) + " has no valid corner count");
        for (long k = 0; k < corners; ++k) {
            long index = -1;
            if (!(in >> index))
                throw InputError(path, "face " + std::to_string(f) + " lists fewer corners than it announces");
            if (index < 0 || index >= vertices)
                throw InputError(path, "face " + std::to_string(f) + " refers to vertex " + std::to_string(index) +
                                           " but the file has " + std::to_string(vertices) + " vertices");
        }
    }
}

}  // namespace

std::string normalize_off_text(const std::string& text, const std::string& path) {
    std::vector<std::string> lines = meaningful_lines(text);
    if (lines.empty()) throw InputError(path, "the file is empty");
    std::istringstream header(lines[0]);
    std::string keyword;
    header >> keyword;
    if (keyword.size() < 3 || keyword.compare(keyword.size() - 3, 3, "OFF") != 0)
        throw InputError(path, "not an OFF file (the header does not start with OFF)");
    if (keyword != "OFF") return text.substr(text.find(keyword));  // COFF, NOFF...: OpenMesh's own checks

    // Counts may follow the keyword on the same line or stand on the next one.
    size_t next = 1;
    long vertices = -1, faces = -1;
    if (!(header >> vertices >> faces)) {
        if (lines.size() < 2) throw InputError(path, "the OFF header has no vertex and face counts");
        std::istringstream counts(lines[1]);
        if (!(counts >> vertices >> faces)) throw InputError(path, "the OFF header has no vertex and face counts");
        next = 2;
    }
    if (vertices < 0 || faces < 0) throw InputError(path, "negative counts in the OFF header");
    if (lines.size() < next + static_cast<size_t>(vertices))
        throw InputError(path, "the header announces " + std::to_string(vertices) +
                                   " vertices but the file ends early");
    check_vertices(lines, next, vertices, path);
    check_faces(lines, next + vertices, vertices, faces, path);

    std::ostringstream out;
    out << "OFF\n" << vertices << ' ' << faces << " 0\n";
    for (size_t i = next; i < lines.size(); ++i) out << lines[i] << '\n';
    return out.str();
}

}  // namespace ccbn
