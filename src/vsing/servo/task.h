// The task interface of the servo QP (Sec. II–IV of the paper): a task linearizes one quantity q of the
// camera pose, q̇ ≈ J v, and asks for a rate r; its stack entry (weight w, gain λ, level) turns it into the
// term w·½‖J v − r‖² of eq. (19). The tasks themselves are in visual_task.h, active_vision_task.h,
// position_task.h and regularization_task.h.
#pragma once

#include <limits>
#include <optional>
#include <string>

#include "vsing/core/pose.h"
#include "vsing/core/projection.h"
#include "vsing/core/singular_locus.h"

namespace vsing::servo {

/// Rows of one task (at most kMaxTaskRows: visual servoing on up to kMaxServoPoints points); fixed capacity,
/// no heap. A scene with more points is refused up front (SimConfig::check, Controller::step).
inline constexpr int kMaxTaskRows = 32;
/// The most object points the servo takes: two rows of L per point in one task. A scene may hold more
/// (vsing::kMaxScenePoints, config/scenario.h, bounds every scene; maps and reconstructions take those);
/// the servo refuses a scene beyond this one.
inline constexpr int kMaxServoPoints = kMaxTaskRows / 2;
using TaskMat = Eigen::Matrix<double, Eigen::Dynamic, 6, 0, kMaxTaskRows, 6>;
using TaskVec = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxTaskRows, 1>;

/// What stays fixed during one run: the object points, S's diagonal and the reference image.
struct ServoScene {
  Points3 points;
  VecX s;             ///< diagonal of S (eq. 12), size 2n
  Features desired;   ///< p* and Z* (observed at the desired pose)
  Pose w_T_desired;
  /// Where L loses rank (make_scene: the cylinder for three points, the exact centres for more): what the
  /// run's closest approach, crossings and avoidance are measured against.
  SingularLocus singular;
  /// A run avoids isolated singular centres when its path stays farther than this from every one (m).
  double near_miss_radius = 0.01;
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
  /// J is the leading rows of the identity (position, regularization): the normal equations then add the
  /// weight to H's diagonal instead of a dense rank-one update per row (the same numbers, exact zeros skipped).
  bool identity = false;
};

/// A task: what it measures and how it asks for its rate, nothing about its weight (the stack entry's).
class Task {
 public:
  virtual ~Task() = default;
  virtual std::string name() const = 0;
  /// Rows of J for this scene (known before the first step: the stack sizes its storage with it).
  virtual int dim(const ServoScene& scene) const = 0;
  /// e, J and r = the task's rate law with gain λ (e.g. r = −λ e for the visual task).
  virtual void update(const TaskInput& in, double gain, TaskRows& out) const = 0;
  /// The quantity q(w_T_c) whose derivative along v at `w_T_lin` (with w_T_c = w_T_lin·exp([δ])) J models,
  /// for the generic finite-difference test; std::nullopt when J is a model, not a derivative (L at the
  /// desired or mean features).
  virtual std::optional<VecX> quantity(const ServoScene& scene, const Pose& w_T_c, const Pose& w_T_lin) const = 0;
};

}  // namespace vsing::servo
