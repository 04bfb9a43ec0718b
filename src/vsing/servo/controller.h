// A servo controller configured by one named struct (parseable from YAML, see config.h): which tasks of
// eq. (19) with their weights and gains (the stack entries), the inequalities, and the law that solves the
// stack: eq. (19) (Eq19Controller), strict priorities, or the classical v = −λ L⁺ e.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "vsing/core/schema.h"
#include "vsing/core/camera.h"
#include "vsing/servo/active_vision_task.h"
#include "vsing/servo/constraint.h"
#include "vsing/servo/eq19_controller.h"
#include "vsing/servo/fov_constraint.h"
#include "vsing/servo/lambda_min_constraint.h"
#include "vsing/servo/position_task.h"
#include "vsing/servo/regularization_task.h"
#include "vsing/servo/velocity_bounds.h"
#include "vsing/servo/visual_task.h"

namespace vsing::servo {

enum class ControllerKind {
  Weighted,      ///< eq. (7)/(17)/(19): weighted least squares; the active-set QP once inequalities exist
  Hierarchical,  ///< strict priorities in the order of `priorities`
  Classical,     ///< v = −λ L⁺ e (the reference law of Figs. 4 and 7)
};
ControllerKind parse_controller_kind(const std::string& name);
std::string to_string(ControllerKind k);
inline config::Choices<ControllerKind> controller_kind_choices() {
  return config::choices<ControllerKind>({ControllerKind::Weighted, ControllerKind::Hierarchical, ControllerKind::Classical},
                                         &to_string, &parse_controller_kind);
}

/// Every option of a controller, one struct per task and per constraint (the scenario's keys: `visual`,
/// `active_vision`, `position`, `regularization`, `velocity_bounds`, `fov`, `lambda_min`, `priorities`).
struct ControllerConfig {
  std::string name = "controller";
  ControllerKind kind = ControllerKind::Weighted;
  VisualOptions visual;               ///< eq. (6)
  ActiveVisionOptions active_vision;  ///< eq. (16), off unless enabled
  PositionOptions position;           ///< eq. (18), off unless enabled
  double regularization = 1e-3;       ///< w of the regularization term w‖v‖² (eq. 7, 17, 19): 2w·I in H
  // Inequalities (they switch the weighted controller to the active-set QP).
  VelocityBoundsOptions velocity_bounds;
  FovOptions fov;                ///< keep the image points inside the camera's image (needs intrinsics)
  LambdaMinOptions lambda_min;   ///< λ̇_min ≥ −γ (λ_min − ε): the paper's suggested E-optimality inequality
  // Strict priorities: task names from the highest level down.
  std::vector<std::string> priorities = {"visual", "active_vision", "position", "regularization"};

  bool has_constraints() const { return velocity_bounds.enabled() || fov.enabled || lambda_min.enabled; }
  /// Throws InputError (no file) naming the first bad option by its scenario key ("active_vision.gain", ...):
  /// a number outside its schema's bounds, or a combination the law cannot take.
  void check() const;

  /// The scenario keys of a controller. The order is the canonical order of a grid's axes (categorical ones
  /// first, in this order, then the numeric ones): it names a grid's cells, so a new key goes at the end of
  /// its section.
  template <class Self, class V>
  static void schema(Self& o, V& v) {
    v.choice("kind", o.kind, controller_kind_choices(),
             "the law: weighted least squares / QP of eq. (19), strict priorities, or v = −λ L⁺ e");
    v.section("active_vision", o.active_vision, "the active-vision task of eq. (16); off unless given", &o.active_vision.enabled);
    v.section("visual", o.visual, "the visual servoing task of eq. (6)");
    v.section("position", o.position, "the position task of eq. (18); off unless given", &o.position.enabled);
    v.number("regularization", o.regularization, config::at_least(0), "",
             "w of the regularization term w‖v‖² of eqs. (7), (17), (19): 2w·I in the normal equations");
    v.section("velocity_bounds", o.velocity_bounds, "|v_i| ≤ bound as QP inequalities");
    v.section("fov", o.fov, "keep the image points inside the image (needs the scenario's camera); on when given", &o.fov.enabled);
    v.section("lambda_min", o.lambda_min, "the E-optimality inequality λ̇_min ≥ −γ (λ_min − ε); on when given", &o.lambda_min.enabled);
    v.custom("priorities", "list of task names",
             "kind: hierarchical: visual, active_vision, position, regularization from the highest level down");
  }
};

/// The outcome of one control step.
struct ControlStep {
  SolveOutput solve;
  double av_metric = std::numeric_limits<double>::quiet_NaN();
  double av_weight = 0.0;    ///< effective active-vision weight (adaptive)
  bool av_degenerate = false;
  Vec6 v = Vec6::Zero();
};

/// One task of the stack: the task, and what the controller gives it (weight of ½‖J v − r‖², gain, level).
struct TaskEntry {
  std::unique_ptr<Task> task;
  double weight = 1.0;  ///< the weight of ½‖J v − r‖² in the cost
  double gain = 0.0;
  int level = 0;        ///< priority level for the hierarchical law (0 = highest)
  TaskRows rows;        ///< this step's rows
};

class Controller {
 public:
  /// `camera` is required when cfg.fov.enabled (vsing::Error otherwise).
  Controller(ControllerConfig cfg, std::optional<Intrinsics> camera);
  const ControllerConfig& config() const { return cfg_; }
  /// One control step at w_T_c with the measured features f (image points, depth estimates).
  /// `scratch_L` receives L at f. No heap allocation once scratch_L has held L and the first step has sized
  /// the stack (a weighted controller on up to 16 points); λ_min is warm-started from the previous step.
  /// Throws vsing::Error when the scene has more points than the tasks' fixed capacity (kMaxServoPoints).
  ControlStep step(const ServoScene& scene, const Pose& w_T_c, const Features& f, MatX6& scratch_L);
  /// The stack's tasks, in configuration order (visual, active vision, position, regularization).
  const std::vector<TaskEntry>& tasks() const { return tasks_; }
  const std::vector<std::unique_ptr<Constraint>>& constraints() const { return constraints_; }
  /// Rows the stack holds for `scene`: task rows and (at most) constraint rows.
  int task_rows(const ServoScene& scene) const;
  int constraint_rows(const ServoScene& scene) const;

 private:
  void size_for(const ServoScene& scene);

  ControllerConfig cfg_;
  std::vector<TaskEntry> tasks_;
  std::vector<std::unique_ptr<Constraint>> constraints_;
  TaskStack stack_;
  std::optional<Eq19Controller> eq19_;
  std::optional<HierarchicalSolver> hierarchical_;
  int av_index_ = -1;
  int sized_for_points_ = -1;
};

/// Throws vsing::Error when a scene of n points does not fit the servo's fixed capacities, naming the
/// option (`points`).
void check_point_count(int n);

}  // namespace vsing::servo
