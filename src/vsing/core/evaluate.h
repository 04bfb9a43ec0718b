// Everything vsing reports at one camera pose: features, metrics of L and F, distance to the cylinder.
#pragma once

#include <cstdint>

#include <cstddef>
#include <optional>

#include "vsing/core/cylinder.h"
#include "vsing/core/metrics.h"
#include "vsing/core/projection.h"
#include "vsing/core/singular_locus.h"

namespace vsing {

/// Why a pose has no metrics.
enum class InvalidReason {
  None,          ///< valid
  BehindCamera,  ///< a point at Z <= z_min
  NonFinite,     ///< finite input, but the numbers overflow or underflow (e.g. a camera 1e150 away): NaN
};
/// "" for None, "behind_camera", "non_finite" (the `reason` column of eval tables).
const char* to_string(InvalidReason r);

/// True when every metric of m is a number (σ, tr F, λ's finite; det L, det F, cond, log det F not NaN; det L
/// only for three points, where L is square): what a valid pose needs besides its points in front.
bool metrics_finite(const Metrics& m, int n_points);

struct PoseEvaluation {
  bool valid = false;     ///< false when a point is at Z <= z_min or a metric is NaN: nothing else is then meaningful
  InvalidReason reason = InvalidReason::BehindCamera;
  int behind_point = -1;  ///< index of the first point behind the camera, when !valid
  Features features;
  Metrics metrics;
  double cyl_distance = 0;  ///< signed distance of the camera centre to the analytic cylinder (3 points)
};

/// The scene an evaluation needs: points, S's diagonal, the analytic cylinder (three points), tolerances.
struct EvalContext {
  Points3 points;
  VecX s;  ///< diagonal of S, size 2n
  /// The singular set (config::make_eval_context: the cylinder for three points, the exact centres for more;
  /// none by default): the distance columns measure to it.
  SingularLocus singular;
  /// The three-point cylinder, when the singular set is one (else null).
  const Cylinder* cylinder() const { return singular.kind == SingularLocus::Kind::Cylinder ? &singular.cylinder : nullptr; }
  double rank_rtol = kDefaultRankRtol;
  double z_min = 1e-9;
};

/// Evaluates one pose; never throws for a point behind the camera (valid = false instead). A pose whose
/// image coordinates, depths or singular values are not finite is invalid too (reason NonFinite); an
/// infinite cond or log det at an exact singularity is a valid answer.
PoseEvaluation evaluate_pose(const Pose& w_T_c, const EvalContext& ctx);

/// Where evaluate_poses writes pose k (row-major arrays the caller owns, e.g. numpy's): xy[k·2n + j],
/// Z[k·n + i], sigma[k·6 + i], and element k of every other array.
struct EvalColumns {
  double *xy = nullptr, *Z = nullptr, *sigma = nullptr;
  int* rank = nullptr;
  double *cond = nullptr, *det_L = nullptr, *trace_F = nullptr, *det_F = nullptr, *logdet_F = nullptr,
         *lambda_min_F = nullptr, *lambda_max_F = nullptr, *cyl_distance = nullptr;
  bool* valid = nullptr;
  std::uint8_t* reason = nullptr;  ///< optional: the InvalidReason of each pose (0 valid, 1 behind_camera, 2 non_finite)
};

/// evaluate_pose of poses[0..count) into columns, the same bits, with no allocation per pose: three points go
/// through the batched metrics kernels (metrics.h). A pose with a point behind the camera gets valid = false,
/// NaN in every number but cyl_distance and rank −1, as `vsing eval` writes it; cyl_distance is NaN without
/// a cylinder (n != 3).
void evaluate_poses(const Pose* poses, std::size_t count, const EvalContext& ctx, const EvalColumns& out);

}  // namespace vsing
