// A dense dual active-set QP solver (Goldfarb–Idnani) sized for the servo problems: 6 unknowns, any number of
// inequalities (a few dozen in practice), a positive-definite Hessian.
#pragma once

#include <string>

#include "vsing/core/types.h"

namespace vsing::servo {

// The rows grow with the scene (four field-of-view rows per point, twelve velocity bounds, ...): heap
// storage, so no user-chosen point count can exceed a fixed capacity.
using ConstraintMat = Eigen::Matrix<double, Eigen::Dynamic, 6>;
using ConstraintVec = Eigen::VectorXd;

/// min ½ vᵀ H v + gᵀ v  subject to  A v ≤ b.
struct QpProblem {
  Mat6 H = Mat6::Identity();
  Vec6 g = Vec6::Zero();
  ConstraintMat A;
  ConstraintVec b;
  int constraints() const { return static_cast<int>(A.rows()); }
};

enum class QpStatus {
  Optimal,        ///< KKT conditions hold to the tolerances
  Infeasible,     ///< a violated constraint depends linearly on active ones with no multiplier to release
  MaxIterations,  ///< the iteration cap was hit (cycling): v is the last iterate
  InvalidInput,   ///< H not positive definite, non-finite data, or b's size differs from A's rows
  Inaccurate,     ///< finished, but a constraint is violated beyond 1e3·tol (accuracy lost): v not trusted
};
std::string to_string(QpStatus s);

struct QpResult {
  QpStatus status = QpStatus::InvalidInput;
  Vec6 v = Vec6::Zero();  ///< always finite; the last iterate (the unconstrained minimum at worst) on failure
  ConstraintVec multipliers;  ///< λ_i ≥ 0, zero for inactive constraints
  int iterations = 0;
  int active = 0;
};

struct QpOptions {
  double feasibility_tol = 1e-9;  ///< on (a_i v − b_i) / max(1, ‖a_i‖)
  int max_iterations = 200;
};

/// Goldfarb & Idnani (1983) dual method: starts at the unconstrained minimum −H⁻¹g and adds the most
/// violated constraint while keeping the multipliers of the active ones ≥ 0; each step solves the
/// equality-constrained problem of the active set densely (range-space, H's Cholesky factor), which is
/// cheap and robust at this size. Linearly dependent constraints are handled by the dual step. The
/// problem is solved in y = Lᵀv (H = LLᵀ) with a Householder QR of the active rows.
QpResult solve_qp(const QpProblem& p, const QpOptions& opt = {});

}  // namespace vsing::servo
