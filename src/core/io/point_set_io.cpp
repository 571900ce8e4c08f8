#include "io/point_set_io.h"

#include <cmath>
#include <cstring>
#include <fstream>
#include <iomanip>
#include <sstream>

#include "io/input_file.h"
#include "io/ply_format.h"
#include "io/text_lines.h"
#include "util/parse_number.h"
#include "io/binary_writing.h"
#include "util/output_files.h"
#include "util/errors.h"

namespace ccbn {
namespace {

bool has_ply_extension(const std::string& path) {
    return path.size() >= 4 && (path.compare(path.size() - 4, 4, ".ply") == 0 || path.compare(path.size() - 4, 4, ".PLY") == 0);
}

PointSet read_ply_points(const std::string& path) {
    const PlyData ply = read_ply(InputBytes(path).view(), path);
    const PlyElementData* vertices = ply.element("vertex");
    if (!vertices) throw InputError(path, "the PLY file has no vertex element");
    const PlyScalarColumn* axes[3] = {vertices->scalar("x"), vertices->scalar("y"), vertices->scalar("z")};
    for (int axis = 0; axis < 3; ++axis)
        if (!axes[axis]) throw InputError(path, std::string("element vertex: no scalar property ") + "xyz"[axis]);
    PointSet set;
    for (size_t i = 0; i < vertices->count; ++i)
        set.points.emplace_back(axes[0]->values[i], axes[1]->values[i], axes[2]->values[i]);
    const PlyScalarColumn* weight = vertices->scalar("weight");
    set.has_weights = weight != nullptr;
    set.weights = weight ? weight->values : std::vector<double>(vertices->count, 0.0);
    if (const PlyScalarColumn* classes = vertices->scalar("class")) {
        for (double c : classes->values) {
            if (c != std::floor(c) || c < 0 || c > 1e6)
                throw InputError(path, "element vertex: property class must hold small non-negative integers");
            set.classes.push_back(static_cast<int>(c));
        }
    }
    if (const PlyScalarColumn* targets = vertices->scalar("target")) {
        set.targets = targets->values;
        for (double t : set.targets)
            if (!(t > 0) || !std::isfinite(t)) throw InputError(path, "a target capacity is not positive and finite");
    }
    return set;
}

PointSet read_text_points(const std::string& path) {
    const InputBytes file(path);
    TextLines lines(without_byte_order_mark(file.view()), '#');
    PointSet set;
    std::string_view line;
    while (lines.next(line)) {
        const std::string where = path + ": " + line_prefix(lines.line_number());
        LineTokens tokens(line);
        double values[4];
        int count = 0;
        for (std::string_view token = tokens.next(); !token.empty(); token = tokens.next(), ++count) {
            const std::optional<double> v = parse_real(token);
            if (!v) throw InputError(where + "'" + std::string(token) + "' is not a number");
            if (count < 4) values[count] = *v;
        }
        if (count != 3 && count != 4)
            throw InputError(where + std::to_string(count) + " values; expected 'x y z' or 'x y z w'");
        const bool weighted = count == 4;
        if (!set.points.empty() && weighted != set.has_weights)
            throw InputError(where + "some lines have a weight and some do not");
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

void write_point_set(std::ostream& out, PointFileFormat format, const std::vector<Vec3>& points,
                     const std::vector<double>& weights, const PointColumns& columns) {
    if (format == PointFileFormat::BinaryPly || format == PointFileFormat::AsciiPly)
        write_ply(out, format == PointFileFormat::BinaryPly, points, weights, columns);
    else if (format == PointFileFormat::Csv)
        write_text(out, ',', true, points, weights, columns);
    else  // .xyz stays "x y z w", the form read_point_set reads back
        write_text(out, ' ', false, points, weights, PointColumns{});
}

void save_point_set(const std::string& path, const std::vector<Vec3>& points, const std::vector<double>& weights,
                    const PointColumns& columns) {
    const PointFileFormat format = point_format_for(path, false);
    write_file_atomically(path, [&](std::ostream& out) { write_point_set(out, format, points, weights, columns); });
}

}  // namespace ccbn
