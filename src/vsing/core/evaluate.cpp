// One-pose evaluation.
#include "vsing/core/evaluate.h"

#include "vsing/core/interaction.h"

#include <cmath>

namespace vsing {

const char* to_string(InvalidReason r) {
  switch (r) {
    case InvalidReason::None: return "";
    case InvalidReason::BehindCamera: return "behind_camera";
    case InvalidReason::NonFinite: return "non_finite";
  }
  return "?";
}

PoseEvaluation evaluate_pose(const Pose& w_T_c, const EvalContext& ctx) {
  PoseEvaluation ev;
  if (ctx.cylinder) ev.cyl_distance = ctx.cylinder->signed_distance(w_T_c.w_c);
  const int n = static_cast<int>(ctx.points.size());
  ev.features.xy.resize(2 * n);
  ev.features.Z.resize(n);
  for (int i = 0; i < n; ++i) {
    const Vec3 c_p = w_T_c.to_camera(ctx.points[i]);
    if (!(c_p.z() > ctx.z_min)) {
      ev.behind_point = i;
      return ev;
    }
    ev.features.Z[i] = c_p.z();
    ev.features.xy[2 * i] = c_p.x() / c_p.z();
    ev.features.xy[2 * i + 1] = c_p.y() / c_p.z();
  }
  if (n == 3)
    ev.metrics = compute_metrics3(interaction_matrix3(ev.features), Vec6(ctx.s), ctx.rank_rtol);
  else
    ev.metrics = compute_metrics(interaction_matrix(ev.features), ctx.s, ctx.rank_rtol);
  const Metrics& m = ev.metrics;
  const bool finite = ev.features.xy.allFinite() && ev.features.Z.allFinite() && m.sigma.allFinite() &&
                      std::isfinite(m.trace_F) && std::isfinite(m.lambda_min_F) && std::isfinite(m.lambda_max_F) &&
                      !std::isnan(m.det_L) && !std::isnan(m.det_F) && !std::isnan(m.cond) && !std::isnan(m.logdet_F);
  ev.valid = finite;
  ev.reason = finite ? InvalidReason::None : InvalidReason::NonFinite;
  return ev;
}

}  // namespace vsing
