#pragma once
// An order of 3D points along a Morton (Z-order) curve: points close in the
// order are close in space. Work that visits points in this order, or data
// stored in it, touches memory coherently; with 100K sites in input order the
// restricted power diagram spent most of its time on cache misses.
#include <vector>

#include "mesh/surface_mesh.h"

namespace ccbn {

/// A permutation: order[k] is the index of the k-th point along the curve
/// (ties, points in one grid cell, by index, so the order is deterministic).
std::vector<int> morton_order(const std::vector<Vec3>& points);

}  // namespace ccbn
