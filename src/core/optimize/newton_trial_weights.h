#pragma once
// The weights a damped Newton step of length tau tries: w + tau dw, with
// each cell's own part of the step rescaled for how a cell's area grows.
//
// Why: the Newton system is the first-order model m_i(w + tau dw) =
// m_i + tau (m^c_i - m_i), and area grows like the square of a cell's size.
// From random points (weights alone), cells start from a hundredth of their
// target up to several times it; a small cell gained several times what the
// model said, swallowed a neighbour, and KMT's test halved the whole step
// for that one cell: 1M sites on bunny00 took steps of 1/8 and 1/4 first.
//
// The model: a cell that keeps its shape while its edges move out by u times
// their distance from its centre holds m (1 + u)^2. Reaching the trial's
// target m + tau (m^c - m) takes u = sqrt(q) - 1, q = target / m, where the
// first-order model moves the edges by (q - 1) / 2: so the cell's own part
// of the step is scaled by 2 / (1 + sqrt(q)). A cell's own part is dw_i less
// the mean of its neighbours' dw weighted by the Hessian entries, since what
// moves its edges is dm_i = sum_j H_ij (dw_i - dw_j) = D_i (dw_i - that mean).
//
// Only cells whose trial target is more than kShapedGrowth times what they
// hold are shaped: there the first-order model is off by a factor. Nearer
// their targets (all cells, once the points are spread by Lloyd steps) the
// trials stay first order. Shaping every cell changed the trajectory on the
// thin-necked dumbbell of tests/hard_meshes.py (F up to 80% higher on three
// seeds of nine; its weight phases all end at their iteration cap), perhaps
// because cells in a band around a thin neck grow along one direction only,
// where area is linear in the edges' move; with the threshold, those runs
// end as with first-order trials. As tau halves, q falls below the
// threshold, so KMT's damped steps exist as before.
#include <Eigen/Core>
#include <vector>

#include "rpd/restricted_power_diagram.h"

namespace ccbn {

/// Trial target over held capacity above which a cell's step is shaped.
constexpr double kShapedGrowth = 4;

/// w + tau dw with each cell's own part of the step shaped as above; cells
/// that are empty or have no neighbour take tau dw as it is.
std::vector<double> newton_trial_weights(const RestrictedPowerDiagram& rpd, const std::vector<double>& weights,
                                         const Eigen::VectorXd& dw, const std::vector<double>& targets,
                                         double tau);

}  // namespace ccbn
