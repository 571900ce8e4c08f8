#pragma once
// The Newton direction of the weight phase: L dw = m^c - m, with L the
// weighted graph Laplacian of the diagram's neighbour pairs (L_ij = -H_ij,
// L_ii = sum_j H_ij; dm/dw = L, NOTES.md). L is singular along constants on
// each connected piece of the adjacency graph: the direction is the one with
// zero mean on every piece, and what it cannot fix (a piece whose cells hold
// more or less than their targets together) is reported for bridging.
#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <vector>

#include "optimize/weight_system_solver.h"
#include "rpd/restricted_power_diagram.h"

namespace ccbn {

struct NewtonDirection {
    Eigen::VectorXd dw;
    std::vector<int> piece_of_site;  ///< connected piece of the adjacency graph
    int pieces = 0;
    double unsolvable_norm = 0;  ///< |rhs part the Laplacian cannot reach|
};

/// L + shift I as a compressed column-major matrix, both triangles stored and
/// each column's rows sorted (as CHOLMOD requires); its nodes renumbered by
/// `numbering` if there is one (site i is node numbering->new_of_old[i]).
Eigen::SparseMatrix<double> weight_laplacian(const RestrictedPowerDiagram& rpd, double shift,
                                             const NodeNumbering* numbering = nullptr);

/// `relative_residual`: how closely L dw must match the reachable part of
/// rhs (an inexact Newton step; see WeightSystemSolver).
/// \throw SolverError if the factorization fails.
NewtonDirection newton_direction(const RestrictedPowerDiagram& rpd, const Eigen::VectorXd& rhs,
                                 WeightSystemSolver& solver, double relative_residual);

}  // namespace ccbn
