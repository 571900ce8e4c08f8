#pragma once
// The variational baselines of the paper's Section 5, on the same diagram
// engine: CVT (L-BFGS on the Voronoi energy, weights 0) and CapCVT (Chen et
// al. 2012: the same energy plus lambda times the capacity variance).
//
//   E(X) = sum_i integral_{V_i} rho |x - x_i|^2  +  lambda (A / M) sum_i (m_i - M / n)^2
//
// A is the area and M the mass; the factor A / M gives both terms the units
// of mass x area, so lambda is unit-free (the paper's lambda = 50).
#include <Eigen/Core>
#include <functional>
#include <vector>

#include "rpd/restricted_power_diagram.h"

namespace ccbn {

struct VariationalParams {
    int iterations = 100;        ///< L-BFGS iterations (the paper's 100)
    double capacity_weight = 0;  ///< lambda: 0 for CVT, 50 for CapCVT
};

struct VariationalEnergy {
    double value = 0;
    Eigen::VectorXd gradient;  ///< dE/dx, 3 per point, in space (not yet tangent)
};

/// E and its gradient from the Voronoi diagram (zero weights) of x:
/// dE/dx_i = 2 m_i (x_i - b_i) + 4 lambda (A/M) sum_j (M_ij - H_ij x_i)(m_i - m_j).
VariationalEnergy variational_energy(const RestrictedPowerDiagram& voronoi, const std::vector<Vec3>& x,
                                     double capacity_weight, double area, double mass);

struct VariationalResult {
    std::vector<Vec3> points;
    std::vector<double> energy;  ///< per iteration, starting with the initial points
};

/// Runs the L-BFGS iterations from `start`; `progress(iteration, energy)` after each.
VariationalResult optimize_variational(const SurfaceMesh& mesh, std::vector<Vec3> start, const VariationalParams& params,
                                       const std::function<void(int, double)>& progress = {});

}  // namespace ccbn
