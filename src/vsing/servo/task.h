// Tasks of the servo QP (Sec. II–IV of the paper): each task linearizes one quantity q of the camera pose,
// q̇ ≈ J v, and asks for a rate r, contributing w·½‖J v − r‖² to the cost of eq. (19).
#pragma once

#include <memory>
#include <optional>
#include <string>

#include "vsing/core/metric_gradient.h"
#include "vsing/core/pose.h"
#include "vsing/core/projection.h"

namespace vsing::servo {

/// Rows of one task (at most kMaxTaskRows: visual servoing on up to 16 points); fixed capacity, no heap.
inline constexpr int kMaxTaskRows = 32;
using TaskMat = Eigen::Matrix<double, Eigen::Dynamic, 6, 0, kMaxTaskRows, 6>;
using TaskVec = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxTaskRows, 1>;

/// What stays fixed during one run: the object points, S's diagonal and the reference image.
struct ServoScene {
  Points3 points;
  VecX s;             ///< diagonal of S (eq. 12), size 2n
  Features desired;   ///< p* and Z* (observed at the desired pose)
  Pose w_T_desired;
};

/// What a task sees at one control step: the pose (for the position task), the features the controller
/// measures (image points, possibly noisy; depths, possibly estimated) and L at those features.
struct TaskInput {
  const ServoScene& scene;
  const Pose& w_T_c;
  const Features& f;
  const MatX6& L;  ///< interaction_matrix(f)
};

/// One linearized task: error e, Jacobian J (dim × 6) and requested rate r; the objective is ½‖J v − r‖².
struct TaskRows {
  TaskVec e;
  TaskMat J;
  TaskVec r;
  double metric = std::numeric_limits<double>::quiet_NaN();  ///< active vision: m(F) at this step
  bool degenerate = false;  ///< the task could not be linearized (non-finite values): J = 0, r = 0
};

class Task {
 public:
  Task(double weight, double gain) : weight_(weight), gain_(gain) {}
  virtual ~Task() = default;
  virtual std::string name() const = 0;
  virtual int dim(const ServoScene& scene) const = 0;
  virtual void update(const TaskInput& in, TaskRows& out) const = 0;
  /// The quantity q(w_T_c) whose derivative along v at `w_T_lin` (with w_T_c = w_T_lin·exp([δ])) J models,
  /// for the generic finite-difference test; std::nullopt when J is a model, not a derivative (L at the
  /// desired or mean features).
  virtual std::optional<VecX> quantity(const ServoScene& scene, const Pose& w_T_c, const Pose& w_T_lin) const = 0;
  double weight() const { return weight_; }
  double gain() const { return gain_; }
  /// The weight of ½‖J v − r‖² in the cost (the regularization's 2w, the weight otherwise).
  virtual double cost_weight() const { return weight_; }
  void set_weight(double w) { weight_ = w; }

 private:
  double weight_, gain_;
};

/// Which L the visual task uses (ViSP's vpServo::CURRENT / DESIRED / MEAN).
enum class InteractionAt { Current, Desired, Mean };
InteractionAt parse_interaction_at(const std::string& name);
std::string to_string(InteractionAt a);

/// Eq. (6): e = p − p*, J = L (at current, desired or mean features), r = −λ e.
class VisualTask : public Task {
 public:
  VisualTask(double weight, double gain, InteractionAt at = InteractionAt::Current)
      : Task(weight, gain), at_(at) {}
  std::string name() const override { return "visual"; }
  int dim(const ServoScene& scene) const override { return 2 * static_cast<int>(scene.points.size()); }
  void update(const TaskInput& in, TaskRows& out) const override;
  std::optional<VecX> quantity(const ServoScene& scene, const Pose& w_T_c, const Pose& w_T_lin) const override;

 private:
  InteractionAt at_;
};

/// The derivative of m(F) in v: eq. (15) with the depths held ("depth_held", the paper's L_F L; old spelling
/// "paper") or the full one with the depth change ("full").
enum class MetricDerivative { DepthHeld, Full, Paper = DepthHeld };
/// ṁ = λ m ("proportional": eq. 16 with e_F = 1/m; old spelling "paper") or d(log m)/dt = λ ("log_rate":
/// scale-free, ṁ/m = λ).
enum class MetricNormalization { Proportional, LogRate, Paper = Proportional };
/// Names: "depth_held" / "full", "proportional" / "log_rate"; the old "paper" is accepted for either.
MetricDerivative parse_metric_derivative(const std::string& name);
MetricNormalization parse_metric_normalization(const std::string& name);
std::string to_string(MetricDerivative d);
std::string to_string(MetricNormalization n);

struct ActiveVisionSpec {
  MetricSpec metric;
  MetricDerivative derivative = MetricDerivative::DepthHeld;
  MetricNormalization normalization = MetricNormalization::Proportional;
};

/// Eq. (16): one row. Proportional normalization: J = dm/dv, r = λ|m| (|m| so log det < 0 still asks for growth);
/// log rate: J = (dm/dv)/|m|, r = λ; for metric logdet, already a logarithm, log rate means J = dm/dv,
/// r = λ. e = 1/m. Non-finite derivatives (log det on the cylinder) make the row inactive (degenerate).
class ActiveVisionTask : public Task {
 public:
  ActiveVisionTask(double weight, double gain, ActiveVisionSpec spec) : Task(weight, gain), spec_(spec) {}
  std::string name() const override { return "active_vision"; }
  int dim(const ServoScene&) const override { return 1; }
  void update(const TaskInput& in, TaskRows& out) const override;
  std::optional<VecX> quantity(const ServoScene& scene, const Pose& w_T_c, const Pose& w_T_lin) const override;
  const ActiveVisionSpec& spec() const { return spec_; }
  /// How λ_min was computed so far (warm-started inverse iteration or the full eigen-solver).
  const EigenWarmStart& eigen_warm_start() const { return warm_; }

 private:
  ActiveVisionSpec spec_;
  // Scratch and the previous smallest eigenvector: a task belongs to one controller, i.e. to one run on one
  // thread, so update() may carry them from step to step.
  mutable MetricGradient grad_;
  mutable EigenWarmStart warm_;
};

/// Eq. (18): e_pos = c_R_w (c_goal − c), J = [I₃ 0], r = λ e_pos (moves the centre toward the goal).
class PositionTask : public Task {
 public:
  PositionTask(double weight, double gain, const Vec3& w_goal) : Task(weight, gain), w_goal_(w_goal) {}
  std::string name() const override { return "position"; }
  int dim(const ServoScene&) const override { return 3; }
  void update(const TaskInput& in, TaskRows& out) const override;
  std::optional<VecX> quantity(const ServoScene& scene, const Pose& w_T_c, const Pose& w_T_lin) const override;
  const Vec3& goal() const { return w_goal_; }

 private:
  Vec3 w_goal_;
};

/// w‖v‖² of eq. (7): J = I₆, r = 0, contributing 2w·½‖v‖² (weight() returns the paper's w).
class RegularizationTask : public Task {
 public:
  explicit RegularizationTask(double weight) : Task(weight, 0.0) {}
  std::string name() const override { return "regularization"; }
  int dim(const ServoScene&) const override { return 6; }
  void update(const TaskInput& in, TaskRows& out) const override;
  std::optional<VecX> quantity(const ServoScene& scene, const Pose& w_T_c, const Pose& w_T_lin) const override;
  /// The weight of ½‖v‖² in the cost: 2w.
  double quadratic_weight() const { return 2.0 * weight(); }
};

/// The weight of ½‖J v − r‖² a task contributes (2w for the regularization, w otherwise).
double cost_weight(const Task& t);

}  // namespace vsing::servo
