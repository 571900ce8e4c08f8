#pragma once
// What the weight phases' linear solves cost: the counts that say whether a
// factor was kept, reused or replaced.

namespace ccbn {

struct WeightSolverStats {
    int factorizations = 0;         ///< Cholesky factorizations of the weight Hessian
    int preconditioned_solves = 0;  ///< Newton systems solved by CG with an earlier factor
    int single_precision_factors = 0;  ///< factors kept in floats for CG (supernodal ones)
    int two_domain_factors = 0;     ///< of those, made in two halves at once (two_domain_factor.h)
    int cg_iterations = 0;          ///< in those solves
    double factor_entries = 0;       ///< nonzeros of all the factors made, summed
    double factor_flops = 0;         ///< floating-point operations of those factorizations
    double analysis_seconds = 0;     ///< fill-reducing orderings and symbolic factorizations
    double factorization_seconds = 0;///< numeric factorizations (with their first solve)
    double cg_seconds = 0;           ///< preconditioned CG
};

}  // namespace ccbn
