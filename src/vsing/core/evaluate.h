// Everything vsing reports at one camera pose: features, metrics of L and F, distance to the cylinder.
#pragma once

#include <optional>

#include "vsing/core/cylinder.h"
#include "vsing/core/metrics.h"
#include "vsing/core/projection.h"

namespace vsing {

struct PoseEvaluation {
  bool valid = false;     ///< false when a point is at Z <= z_min: nothing else is then meaningful
  int behind_point = -1;  ///< index of the first point behind the camera, when !valid
  Features features;
  Metrics metrics;
  double cyl_distance = 0;  ///< signed distance of the camera centre to the analytic cylinder (3 points)
};

/// The scene an evaluation needs: points, S's diagonal, the analytic cylinder (three points), tolerances.
struct EvalContext {
  Points3 points;
  VecX s;  ///< diagonal of S, size 2n
  std::optional<Cylinder> cylinder;
  double rank_rtol = kDefaultRankRtol;
  double z_min = 1e-9;
};

/// Evaluates one pose; never throws for a point behind the camera (valid = false instead).
PoseEvaluation evaluate_pose(const Pose& w_T_c, const EvalContext& ctx);

}  // namespace vsing
