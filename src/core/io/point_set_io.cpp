#include "io/point_set_io.h"

#include <cmath>
#include <fstream>
#include <sstream>

#include "io/ply_reader.h"
#include "util/errors.h"

namespace ccbn {
namespace {

bool has_ply_extension(const std::string& path) {
    return path.size() >= 4 && (path.compare(path.size() - 4, 4, ".ply") == 0 || path.compare(path.size() - 4, 4, ".PLY") == 0);
}

PointSet read_ply_points(const std::string& path) {
    PlyVertices ply = read_ply_vertices(path);
    for (const char* axis : {"x", "y", "z"})
        if (!ply.properties.count(axis)) throw InputError(path, std::string("the PLY vertices have no property ") + axis);
    PointSet set;
    const auto &x = ply.properties["x"], &y = ply.properties["y"], &z = ply.properties["z"];
    for (size_t i = 0; i < ply.count; ++i) set.points.emplace_back(x[i], y[i], z[i]);
    set.has_weights = ply.properties.count("weight") > 0;
    set.weights = set.has_weights ? ply.properties["weight"] : std::vector<double>(ply.count, 0.0);
    return set;
}

PointSet read_text_points(const std::string& path) {
    std::ifstream in(path);
    if (!in) throw InputError(path, "cannot open the file (missing or unreadable)");
    PointSet set;
    std::string line;
    int line_number = 0;
    while (std::getline(in, line)) {
        ++line_number;
        size_t start = line.find_first_not_of(" \t\r");
        if (start == std::string::npos || line[start] == '#') continue;
        std::istringstream words(line);
        std::vector<double> values;
        std::string token;
        while (words >> token) {
            char* end = nullptr;
            double v = std::strtod(token.c_str(), &end);
            if (*end != '\0') throw InputError(path, "line " + std::to_string(line_number) + ": '" + token + "' is not a number");
            values.push_back(v);
        }
        if (values.size() != 3 && values.size() != 4)
            throw InputError(path, "line " + std::to_string(line_number) + " has " + std::to_string(values.size()) +
                                       " values; expected 'x y z' or 'x y z w'");
        bool weighted = values.size() == 4;
        if (!set.points.empty() && weighted != set.has_weights)
            throw InputError(path, "line " + std::to_string(line_number) + ": some lines have a weight and some do not");
        set.has_weights = weighted;
        set.points.emplace_back(values[0], values[1], values[2]);
        set.weights.push_back(weighted ? values[3] : 0.0);
    }
    return set;
}

}  // namespace

PointSet read_point_set(const std::string& path) {
    PointSet set = has_ply_extension(path) ? read_ply_points(path) : read_text_points(path);
    if (set.points.empty()) throw InputError(path, "the point set is empty");
    for (size_t i = 0; i < set.points.size(); ++i)
        if (!set.points[i].allFinite() || !std::isfinite(set.weights[i]))
            throw InputError(path, "point " + std::to_string(i) + " has a non-finite value");
    return set;
}

}  // namespace ccbn
