#include "io/point_set_io.h"

#include <cmath>
#include <cstring>
#include <fstream>
#include <iomanip>
#include <sstream>

#include "io/ply_reader.h"
#include "io/binary_writing.h"
#include "util/atomic_file.h"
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
    if (ply.properties.count("class"))
        for (double c : ply.properties["class"]) set.classes.push_back(static_cast<int>(c));
    if (ply.properties.count("target")) {
        set.targets = ply.properties["target"];
        for (double t : set.targets)
            if (!(t > 0) || !std::isfinite(t)) throw InputError(path, "a target capacity is not positive and finite");
    }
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

namespace ccbn {
namespace {

void write_ply(std::ostream& out, bool binary, const std::vector<Vec3>& points, const std::vector<double>& weights,
               const PointColumns& columns) {
    out << "ply\nformat " << (binary ? "binary_little_endian" : "ascii") << " 1.0\ncomment ccbn point set\n"
        << "element vertex " << points.size() << "\nproperty double x\nproperty double y\nproperty double z\n"
        << "property double weight\n";
    for (const auto& [name, values] : columns.doubles) out << "property double " << name << "\n";
    for (const auto& [name, values] : columns.ints) out << "property int " << name << "\n";
    out << "end_header\n" << std::setprecision(17);
    for (size_t i = 0; i < points.size(); ++i) {
        double row[4] = {points[i].x(), points[i].y(), points[i].z(), weights[i]};
        if (binary) {
            for (double v : row) write_raw(out, v);
            for (const auto& column : columns.doubles) write_raw(out, (*column.second)[i]);
            for (const auto& column : columns.ints) write_raw(out, static_cast<std::int32_t>((*column.second)[i]));
            continue;
        }
        out << row[0] << ' ' << row[1] << ' ' << row[2] << ' ' << row[3];
        for (const auto& column : columns.doubles) out << ' ' << (*column.second)[i];
        for (const auto& column : columns.ints) out << ' ' << (*column.second)[i];
        out << '\n';
    }
}

void write_text(std::ostream& out, char separator, bool header, const std::vector<Vec3>& points,
                const std::vector<double>& weights, const PointColumns& columns) {
    out << std::setprecision(17);
    if (header) {
        out << "x,y,z,weight";
        for (const auto& column : columns.doubles) out << ',' << column.first;
        for (const auto& column : columns.ints) out << ',' << column.first;
        out << '\n';
    }
    for (size_t i = 0; i < points.size(); ++i) {
        out << points[i].x() << separator << points[i].y() << separator << points[i].z() << separator << weights[i];
        for (const auto& column : columns.doubles) out << separator << (*column.second)[i];
        for (const auto& column : columns.ints) out << separator << (*column.second)[i];
        out << '\n';
    }
}

}  // namespace

PointFileFormat point_format_for(const std::string& path, bool ascii) {
    auto ends_with = [&](const char* ext) {
        size_t n = std::strlen(ext);
        return path.size() >= n && path.compare(path.size() - n, n, ext) == 0;
    };
    if (ends_with(".ply")) return ascii ? PointFileFormat::AsciiPly : PointFileFormat::BinaryPly;
    if (ends_with(".xyz")) return PointFileFormat::Xyz;
    if (ends_with(".csv")) return PointFileFormat::Csv;
    throw InputError(path, "unknown point file extension (expected .ply, .xyz or .csv)");
}

void write_point_set(const std::string& path, PointFileFormat format, const std::vector<Vec3>& points,
                     const std::vector<double>& weights, const PointColumns& columns) {
    const bool binary = format == PointFileFormat::BinaryPly;
    write_file_atomically(
        path,
        [&](std::ostream& out) {
            if (format == PointFileFormat::BinaryPly || format == PointFileFormat::AsciiPly)
                write_ply(out, binary, points, weights, columns);
            else if (format == PointFileFormat::Csv)
                write_text(out, ',', true, points, weights, columns);
            else  // .xyz stays "x y z w", the form read_point_set reads back
                write_text(out, ' ', false, points, weights, PointColumns{});
        },
        binary);
}

}  // namespace ccbn
