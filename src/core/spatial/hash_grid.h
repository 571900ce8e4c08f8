#pragma once
// Points in a hash grid of equal cubic cells: what lies within one cell
// width of p is in the 27 cells around p's. For incremental searches (the
// samples of Poisson-disk sampling, the targets of feature snapping), where
// a kd-tree would have to be rebuilt at every insertion.
#include <Eigen/Core>
#include <cmath>
#include <cstdint>
#include <unordered_map>
#include <utility>
#include <vector>

#include "mesh/surface_mesh.h"

namespace ccbn {

template <class Value>
class HashGrid {
public:
    explicit HashGrid(double cell) : cell_(cell > 0 ? cell : 1) {}

    void add(const Vec3& p, const Value& value) { cells_[key(cell_of(p))].push_back({p, value}); }

    /// Calls visit(position, value) for every entry in the 27 cells around p,
    /// until it returns true; returns whether one did.
    template <class Visit>
    bool any_near(const Vec3& p, const Visit& visit) const {
        const Eigen::Vector3i c = cell_of(p);
        for (int dx = -1; dx <= 1; ++dx)
            for (int dy = -1; dy <= 1; ++dy)
                for (int dz = -1; dz <= 1; ++dz) {
                    auto it = cells_.find(key(c + Eigen::Vector3i(dx, dy, dz)));
                    if (it == cells_.end()) continue;
                    for (const auto& [q, value] : it->second)
                        if (visit(q, value)) return true;
                }
        return false;
    }

private:
    Eigen::Vector3i cell_of(const Vec3& p) const {
        return Eigen::Vector3i(int(std::floor(p.x() / cell_)), int(std::floor(p.y() / cell_)),
                               int(std::floor(p.z() / cell_)));
    }
    static std::uint64_t key(const Eigen::Vector3i& c) {
        return (std::uint64_t(std::uint32_t(c.x())) * 73856093u) ^ (std::uint64_t(std::uint32_t(c.y())) << 21) ^
               (std::uint64_t(std::uint32_t(c.z())) << 42);
    }

    double cell_;
    std::unordered_map<std::uint64_t, std::vector<std::pair<Vec3, Value>>> cells_;
};

}  // namespace ccbn
