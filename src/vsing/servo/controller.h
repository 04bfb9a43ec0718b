// A servo controller configured by one named struct (parseable from YAML, see config.h): which tasks of
// eq. (19), their weights and gains, inequalities, the solver, and the adaptive active-vision weight.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "vsing/io/scenario.h"
#include "vsing/servo/solver.h"
#include "vsing/servo/task.h"

namespace vsing::servo {

enum class ControllerKind {
  Weighted,      ///< eq. (7)/(17)/(19): weighted least squares; the active-set QP once inequalities exist
  Hierarchical,  ///< strict priorities in the order of `priorities`
  Classical,     ///< v = −λ L⁺ e (the reference law of Figs. 4 and 7)
};
ControllerKind parse_controller_kind(const std::string& name);
std::string to_string(ControllerKind k);

/// Adaptive active-vision weight (the paper's Sec. V discussion): w_F,eff = w_F · clamp((q0 / q)^power, 1,
/// max_factor), q = σ_min(L) or λ_min(F) at the current features; w_F,eff = w_F while q ≥ q0, and it rises
/// as the camera nears the cylinder (q → 0) until max_factor.
struct AdaptiveWeight {
  bool enabled = false;
  std::string on = "sigma_min";  ///< "sigma_min" or "lambda_min"
  double threshold = 0.1;        ///< q0
  double power = 2.0;
  double max_factor = 1e3;
};

struct ControllerConfig {
  std::string name = "controller";
  ControllerKind kind = ControllerKind::Weighted;
  // Visual servoing (eq. 6).
  double vs_weight = 1.0, vs_gain = 1.0;
  InteractionAt vs_interaction = InteractionAt::Current;
  // Active vision (eq. 16).
  bool active_vision = false;
  double av_weight = 1.0, av_gain = 1.0;
  ActiveVisionSpec av;
  AdaptiveWeight av_adaptive;
  // Position (eq. 18); the goal is the camera centre in the world frame.
  bool position = false;
  double pos_weight = 1.0, pos_gain = 1.0;
  Vec3 pos_goal = Vec3::Zero();
  // Regularization w‖v‖² (eq. 7).
  double regularization = 1e-3;
  // Inequalities (they switch the weighted controller to the active-set QP).
  std::optional<double> v_max_linear, v_max_angular;  ///< |v_i| bounds (m/s, rad/s)
  bool fov = false;             ///< keep the image points inside the camera's image (needs intrinsics)
  double fov_margin_px = 0.0;
  double fov_gain = 5.0;        ///< ẋ ≤ γ (x_max − x): the linearized visibility inequality
  bool lambda_min_constraint = false;  ///< λ̇_min ≥ −γ (λ_min − ε): the paper's suggested E-optimality inequality
  double lambda_min_eps = 1e-3;
  double lambda_min_gain = 5.0;
  // Strict priorities: task names from the highest level down.
  std::vector<std::string> priorities = {"visual", "active_vision", "position", "regularization"};

  bool has_constraints() const { return v_max_linear || v_max_angular || fov || lambda_min_constraint; }
  /// Throws vsing::Error naming the first bad option (negative weights or gains, ...).
  void validate() const;
};

/// The outcome of one control step.
struct ControlStep {
  SolveOutput solve;
  double av_metric = std::numeric_limits<double>::quiet_NaN();
  double av_weight = 0.0;    ///< effective active-vision weight (adaptive)
  bool av_degenerate = false;
  Vec6 v = Vec6::Zero();
};

class Controller {
 public:
  /// `camera` is required when cfg.fov (vsing::Error otherwise).
  Controller(ControllerConfig cfg, std::optional<Intrinsics> camera);
  const ControllerConfig& config() const { return cfg_; }
  /// One control step at w_T_c with the measured features f (image points, depth estimates).
  /// `scratch_L` receives L at f. No heap allocation once scratch_L has held L (a weighted or bounded
  /// controller on up to 16 points); λ_min is warm-started from the previous step.
  ControlStep step(const ServoScene& scene, const Pose& w_T_c, const Features& f, MatX6& scratch_L);
  /// The tasks, in configuration order (for tests).
  const std::vector<std::unique_ptr<Task>>& tasks() const { return tasks_; }

 private:
  ControllerConfig cfg_;
  std::optional<Intrinsics> camera_;
  std::vector<std::unique_ptr<Task>> tasks_;
  std::vector<TaskRows> rows_;
  std::vector<int> levels_;
  TaskStack stack_;
  std::unique_ptr<Solver> solver_;
  int av_index_ = -1;
  MetricGradient lmin_grad_;      ///< the λ_min inequality's gradient (scratch)
  EigenWarmStart lmin_warm_;
};

}  // namespace vsing::servo
