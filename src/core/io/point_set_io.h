#pragma once
// Weighted point sets on disk: PLY (vertex x, y, z and optional weight, any
// scalar type, ascii or binary) or text lines "x y z [w]".
#include <ostream>
#include <string>
#include <vector>

#include "mesh/surface_mesh.h"

namespace ccbn {

struct PointSet {
    std::vector<Vec3> points;
    std::vector<double> weights;  ///< zeros when the file has none
    bool has_weights = false;
    std::vector<int> classes;  ///< PLY vertex property `class` (multi-capacity), empty if absent
    std::vector<double> targets;  ///< PLY vertex property `target` (target capacities), empty if absent
};

/// \throw InputError naming the file and the reason (missing, malformed,
///        empty, non-finite values).
PointSet read_point_set(const std::string& path);

/// Extra per-point columns written after x, y, z, weight (all doubles), e.g.
/// "capacity" or "target"; integer columns (e.g. "class") are written as int.
struct PointColumns {
    std::vector<std::pair<std::string, const std::vector<double>*>> doubles;
    std::vector<std::pair<std::string, const std::vector<int>*>> ints;
};

enum class PointFileFormat { BinaryPly, AsciiPly, Xyz, Csv };

/// From the extension: .ply (binary unless `ascii`), .xyz, .csv.
/// \throw InputError for another extension.
PointFileFormat point_format_for(const std::string& path, bool ascii);

/// The file's bytes, 17 significant digits in text formats (a double read
/// back is the double written).
void write_point_set(std::ostream& out, PointFileFormat format, const std::vector<Vec3>& points,
                     const std::vector<double>& weights, const PointColumns& columns = {});
/// The same into a file, atomically, in the format its name says.
/// \throw OutputError naming the path.
void save_point_set(const std::string& path, const std::vector<Vec3>& points, const std::vector<double>& weights,
                    const PointColumns& columns = {});

}  // namespace ccbn
