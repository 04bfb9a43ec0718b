// Solvers behind one interface: a stack of linearized tasks (and inequalities) in, a velocity screw out.
// Weighted least squares in closed form (eq. 7, 17, 19), the constrained QP (active set), strict priorities
// (each level in the null space of the levels above), and the classical law v = −λ L⁺ e.
#pragma once

#include <string>
#include <vector>

#include "vsing/servo/qp.h"
#include "vsing/servo/task.h"

namespace vsing::servo {

/// One task's rows in the stack: weight of ½‖J v − r‖² and its priority level (0 = highest).
struct StackEntry {
  const TaskRows* rows = nullptr;
  double weight = 1.0;
  int level = 0;
};

/// Tasks plus the inequalities A v ≤ b: the first constraints() rows of A and b hold this step's rows. The
/// controller reserves the rows its constraints can write (counted up front), so a step does not allocate.
struct TaskStack {
  std::vector<StackEntry> tasks;
  ConstraintMat A;
  ConstraintVec b;
  int rows = 0;  ///< rows of A and b in use
  /// Empties the stack, keeping the storage.
  void clear() {
    tasks.clear();
    rows = 0;
  }
  /// Storage for `n` constraint rows (allocates once).
  void reserve_constraints(int n);
  int constraints() const { return rows; }
  /// Appends the row a v ≤ bi (the storage grows past the reserved rows).
  void add_constraint(const Row6& a, double bi);
};

enum class SolveStatus {
  Ok,
  Infeasible,     ///< constraints cannot all hold: the fallback velocity was used
  Failed,         ///< the QP failed otherwise (cycling, not positive definite): fallback used
};
std::string to_string(SolveStatus s);

struct SolveOutput {
  Vec6 v = Vec6::Zero();  ///< always finite
  SolveStatus status = SolveStatus::Ok;
  QpStatus qp = QpStatus::Optimal;
  int iterations = 0;
};

class Solver {
 public:
  virtual ~Solver() = default;
  virtual std::string name() const = 0;
  virtual SolveOutput solve(const TaskStack& stack) const = 0;
};

/// H = Σ w Jᵀ J, g = −Σ w Jᵀ r (levels ignored).
void normal_equations(const TaskStack& stack, Mat6& H, Vec6& g);

/// Minimizes Σ w ½‖J v − r‖² in closed form: H v = −g by LDLT (pivoted), a pseudo-inverse when H is
/// singular. Precondition: no constraints (asserted; use ActiveSetSolver).
class WeightedLeastSquares : public Solver {
 public:
  std::string name() const override { return "weighted_ls"; }
  SolveOutput solve(const TaskStack& stack) const override;
};

/// The same cost subject to A v ≤ b (solve_qp). When infeasible: the closed-form solution scaled down until
/// it meets the constraints that v = 0 satisfies (velocity bounds), status Infeasible.
class ActiveSetSolver : public Solver {
 public:
  explicit ActiveSetSolver(QpOptions opt = {}) : opt_(opt) {}
  std::string name() const override { return "active_set_qp"; }
  SolveOutput solve(const TaskStack& stack) const override;

 private:
  QpOptions opt_;
};

/// Strict priorities (Siciliano & Slotine; Kanoun et al. for the equality part): level k minimizes its
/// weighted residual in the null space of levels < k: z = (J_k N)⁺ (r_k − J_k v), v += N z,
/// N −= (J_k N)⁺ (J_k N). Pseudo-inverses by SVD, singular values below rtol·‖J_k‖_F dropped (relative to
/// the level's own Jacobian, so directions used up above are not re-opened by rounding noise).
/// Constraints are not supported (asserted).
class HierarchicalSolver : public Solver {
 public:
  explicit HierarchicalSolver(double rtol = 1e-9) : rtol_(rtol) {}
  std::string name() const override { return "hierarchical"; }
  SolveOutput solve(const TaskStack& stack) const override;

 private:
  double rtol_;
};

/// The classical law v = −λ L⁺ e (ViSP's vpServo pseudo-inverse), SVD with singular values below
/// rtol·σ_max dropped, so it stays finite on the cylinder (L⁺ is then the rank-5 pseudo-inverse).
/// `rcond_lower_bound`: a proven lower bound of 1/(‖L‖₁‖L⁻¹‖₁) for square L (e.g. σ_min/(6σ_max)), when the
/// caller knows one; the LU's condition estimate is skipped when the bound alone decides (same result).
Vec6 classical_velocity(const MatX6& L, const VecX& e, double gain, double rtol = 1e-12, double rcond_lower_bound = 0);

}  // namespace vsing::servo
