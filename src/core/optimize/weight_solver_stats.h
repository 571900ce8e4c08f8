#pragma once
// What the weight phases' linear solves cost: the counts that say whether a
// factor was kept, reused or replaced.

namespace ccbn {

struct WeightSolverStats {
    int factorizations = 0;         ///< Cholesky factorizations of the weight Hessian
    int preconditioned_solves = 0;  ///< Newton systems solved by CG with an earlier factor
    int cg_iterations = 0;          ///< in those solves
};

}  // namespace ccbn
