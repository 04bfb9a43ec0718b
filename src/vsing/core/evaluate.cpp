// One-pose evaluation.
#include "vsing/core/evaluate.h"

#include <cstdint>
#include <limits>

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

bool metrics_finite(const Metrics& m, int n_points) {
  return m.sigma.allFinite() && std::isfinite(m.trace_F) && std::isfinite(m.lambda_min_F) &&
         std::isfinite(m.lambda_max_F) &&
         (n_points != 3 || !std::isnan(m.det_L)) &&  // det L is NaN by definition for a non-square L
         !std::isnan(m.det_F) && !std::isnan(m.cond) && !std::isnan(m.logdet_F);
}

PoseEvaluation evaluate_pose(const Pose& w_T_c, const EvalContext& ctx) {
  PoseEvaluation ev;
  if (ctx.cylinder()) ev.cyl_distance = ctx.cylinder()->signed_distance(w_T_c.w_c);
  const int n = static_cast<int>(ctx.points.size());
  ev.features.xy.resize(2 * n);
  ev.features.Z.resize(n);
  for (int i = 0; i < n; ++i) {
    const Vec3 c_p = w_T_c.to_camera(ctx.points[i]);
    if (!c_p.allFinite()) {  // a non-finite pose (or one that overflows): not "behind the camera"
      ev.reason = InvalidReason::NonFinite;
      return ev;
    }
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
  const bool finite = ev.features.xy.allFinite() && ev.features.Z.allFinite() && metrics_finite(ev.metrics, n);
  ev.valid = finite;
  ev.reason = finite ? InvalidReason::None : InvalidReason::NonFinite;
  return ev;
}

namespace {

void store_invalid(std::size_t k, int n, const EvalColumns& o, InvalidReason why);

// The metrics of pose k, whose features are already in o; a pose whose numbers overflow (finite input, e.g.
// a camera 1e150 away) is invalid as in evaluate_pose.
void store(const Metrics& m, std::size_t k, int n, const EvalColumns& o) {
  bool finite = metrics_finite(m, n);
  for (int i = 0; i < 2 * n && finite; ++i) finite = std::isfinite(o.xy[2 * n * k + i]);
  for (int i = 0; i < n && finite; ++i) finite = std::isfinite(o.Z[n * k + i]);
  if (!finite) {
    store_invalid(k, n, o, InvalidReason::NonFinite);
    return;
  }
  o.valid[k] = true;
  if (o.reason) o.reason[k] = static_cast<std::uint8_t>(InvalidReason::None);
  for (int i = 0; i < 6; ++i) o.sigma[6 * k + i] = m.sigma[i];
  o.rank[k] = m.rank;
  o.cond[k] = m.cond, o.det_L[k] = m.det_L, o.trace_F[k] = m.trace_F, o.det_F[k] = m.det_F;
  o.logdet_F[k] = m.logdet_F, o.lambda_min_F[k] = m.lambda_min_F, o.lambda_max_F[k] = m.lambda_max_F;
}

void store_invalid(std::size_t k, int n, const EvalColumns& o, InvalidReason why) {
  constexpr double nan = std::numeric_limits<double>::quiet_NaN();
  for (int i = 0; i < 2 * n; ++i) o.xy[2 * n * k + i] = nan;
  for (int i = 0; i < n; ++i) o.Z[n * k + i] = nan;
  for (int i = 0; i < 6; ++i) o.sigma[6 * k + i] = nan;
  o.rank[k] = -1;
  for (double* c : {o.cond, o.det_L, o.trace_F, o.det_F, o.logdet_F, o.lambda_min_F, o.lambda_max_F}) c[k] = nan;
  o.valid[k] = false;
  if (o.reason) o.reason[k] = static_cast<std::uint8_t>(why);
}

}  // namespace

void evaluate_poses(const Pose* poses, std::size_t count, const EvalContext& ctx, const EvalColumns& out) {
  const int n = static_cast<int>(ctx.points.size());
  for (std::size_t k = 0; k < count; ++k)
    out.cyl_distance[k] = ctx.cylinder() ? ctx.cylinder()->signed_distance(poses[k].w_c) : std::numeric_limits<double>::quiet_NaN();
  if (n != 3) {
    for (std::size_t k = 0; k < count; ++k) {
      const PoseEvaluation ev = evaluate_pose(poses[k], ctx);
      if (!ev.valid) {  // behind the camera, or non-finite (its features and metrics are then NaN anyway)
        store_invalid(k, n, out, ev.reason);
        continue;
      }
      for (int i = 0; i < 2 * n; ++i) out.xy[2 * n * k + i] = ev.features.xy[i];
      for (int i = 0; i < n; ++i) out.Z[n * k + i] = ev.features.Z[i];
      store(ev.metrics, k, n, out);
    }
    return;
  }
  // The features exactly as evaluate_pose computes them, L as interaction_matrix3 stacks it; the poses with
  // every point in front fill the lanes of a batch (unused lanes repeat lane 0, a finite matrix).
  const Vec6 s(ctx.s);
  Batch6 batch;
  Metrics m[kLanes6];
  std::size_t pending[kLanes6];
  int lanes = 0;
  auto flush = [&] {
    if (lanes == 1) {  // one matrix: the one-matrix kernel, the same bytes for a sixteenth of the work
      Mat6 L0;
      for (int i = 0; i < 6; ++i)
        for (int j = 0; j < 6; ++j) L0(i, j) = batch.a[i][j][0];
      store(compute_metrics3(L0, s, ctx.rank_rtol), pending[0], 3, out);
      lanes = 0;
      return;
    }
    for (int l = lanes; l < kLanes6; ++l)
      for (int i = 0; i < 6; ++i)
        for (int j = 0; j < 6; ++j) batch.a[i][j][l] = batch.a[i][j][0];
    compute_metrics3(batch, s, ctx.rank_rtol, m, lanes);
    for (int l = 0; l < lanes; ++l) store(m[l], pending[l], 3, out);
    lanes = 0;
  };
  for (std::size_t k = 0; k < count; ++k) {
    Mat6 L;
    bool ok = true;
    InvalidReason why = InvalidReason::BehindCamera;
    for (int i = 0; i < 3 && ok; ++i) {
      const Vec3 c_p = poses[k].to_camera(ctx.points[i]);
      if (!c_p.allFinite()) why = InvalidReason::NonFinite;  // as evaluate_pose: not "behind the camera"
      if (!c_p.allFinite() || !(c_p.z() > ctx.z_min)) {
        ok = false;
        break;
      }
      const double x = c_p.x() / c_p.z(), y = c_p.y() / c_p.z();
      out.xy[6 * k + 2 * i] = x, out.xy[6 * k + 2 * i + 1] = y, out.Z[3 * k + i] = c_p.z();
      L.middleRows<2>(2 * i) = interaction_point(x, y, c_p.z());
    }
    if (!ok) {
      store_invalid(k, 3, out, why);
      continue;
    }
    batch.set(lanes, L);
    pending[lanes++] = k;
    if (lanes == kLanes6) flush();
  }
  if (lanes > 0) flush();
}

}  // namespace vsing
