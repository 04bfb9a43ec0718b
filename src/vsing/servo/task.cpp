// Visual servoing, active vision, position and regularization tasks.
#include "vsing/servo/task.h"

#include <cmath>

#include "vsing/core/interaction.h"

namespace vsing::servo {

InteractionAt parse_interaction_at(const std::string& name) {
  if (name == "current") return InteractionAt::Current;
  if (name == "desired") return InteractionAt::Desired;
  if (name == "mean") return InteractionAt::Mean;
  throw Error("unknown interaction '" + name + "': expected one of current, desired, mean");
}
std::string to_string(InteractionAt a) {
  switch (a) {
    case InteractionAt::Current: return "current";
    case InteractionAt::Desired: return "desired";
    case InteractionAt::Mean: return "mean";
  }
  return "?";
}
MetricDerivative parse_metric_derivative(const std::string& name) {
  if (name == "depth_held" || name == "paper") return MetricDerivative::DepthHeld;
  if (name == "full") return MetricDerivative::Full;
  throw Error("unknown derivative '" + name + "': expected one of depth_held, full (old spelling: paper)");
}
MetricNormalization parse_metric_normalization(const std::string& name) {
  if (name == "proportional" || name == "paper") return MetricNormalization::Proportional;
  if (name == "log_rate") return MetricNormalization::LogRate;
  throw Error("unknown normalization '" + name + "': expected one of proportional, log_rate (old spelling: paper)");
}
std::string to_string(MetricDerivative d) { return d == MetricDerivative::DepthHeld ? "depth_held" : "full"; }
std::string to_string(MetricNormalization n) { return n == MetricNormalization::Proportional ? "proportional" : "log_rate"; }

double cost_weight(const Task& t) { return t.cost_weight(); }

// ---- visual servoing (eq. 6) ----
void VisualTask::update(const TaskInput& in, TaskRows& out) const {
  out.e = in.f.xy - in.scene.desired.xy;
  switch (at_) {
    case InteractionAt::Current: out.J = in.L; break;
    case InteractionAt::Desired: out.J = interaction_matrix(in.scene.desired); break;
    case InteractionAt::Mean: out.J = 0.5 * (in.L + interaction_matrix(in.scene.desired)); break;
  }
  out.r = -gain() * out.e;
  out.degenerate = false;
}

std::optional<VecX> VisualTask::quantity(const ServoScene& scene, const Pose& w_T_c, const Pose&) const {
  if (at_ != InteractionAt::Current) return std::nullopt;
  return observe(w_T_c, scene.points).xy;
}

// ---- active vision (eq. 16) ----
namespace {
bool uses_log_value(const ActiveVisionSpec& s) {
  return s.normalization == MetricNormalization::LogRate && s.metric.kind != MetricKind::LogDet;
}
}  // namespace

void ActiveVisionTask::update(const TaskInput& in, TaskRows& out) const {
  metric_gradient(in.f, in.scene.s, spec_.metric, grad_, &warm_);
  const MetricGradient& g = grad_;
  Row6 d = spec_.derivative == MetricDerivative::DepthHeld ? g.d_v_paper : g.d_v_full;
  const double m = g.value;
  const double am = std::abs(m);
  out.metric = m;
  out.e.resize(1);
  out.e[0] = 1.0 / m;
  out.J.resize(1, 6);
  out.r.resize(1);
  double rate;
  if (spec_.normalization == MetricNormalization::Proportional) {
    rate = gain() * am;
  } else if (spec_.metric.kind == MetricKind::LogDet) {
    rate = gain();
  } else {
    d /= am;
    rate = gain();
  }
  out.degenerate = !(d.allFinite() && std::isfinite(rate));
  if (out.degenerate) {
    out.J.setZero();
    out.r.setZero();
  } else {
    out.J.row(0) = d;
    out.r[0] = rate;
  }
}

std::optional<VecX> ActiveVisionTask::quantity(const ServoScene& scene, const Pose& w_T_c, const Pose& w_T_lin) const {
  Features f = observe(w_T_c, scene.points);
  if (spec_.derivative == MetricDerivative::DepthHeld) f.Z = observe(w_T_lin, scene.points).Z;  // eq. (15): Z held
  const double m = metric_value(f, scene.s, spec_.metric);
  VecX q(1);
  if (uses_log_value(spec_)) {
    // update() uses dm/|m| = sign(m) d(log|m|), with the sign of m at the linearization pose.
    const double m0 = metric_value(observe(w_T_lin, scene.points), scene.s, spec_.metric);
    q[0] = std::log(std::abs(m)) * (m0 < 0 ? -1.0 : 1.0);
  } else {
    q[0] = m;
  }
  return q;
}

// ---- position (eq. 18) ----
void PositionTask::update(const TaskInput& in, TaskRows& out) const {
  out.e = in.w_T_c.w_R_c.transpose() * (w_goal_ - in.w_T_c.w_c);
  out.J.setZero(3, 6);
  out.J.leftCols<3>().setIdentity();
  out.r = gain() * out.e;
  out.degenerate = false;
}

std::optional<VecX> PositionTask::quantity(const ServoScene&, const Pose& w_T_c, const Pose& w_T_lin) const {
  // The centre's displacement in the linearization frame: its rate is the translational velocity.
  return VecX(w_T_lin.w_R_c.transpose() * (w_T_c.w_c - w_T_lin.w_c));
}

// ---- regularization (eq. 7) ----
void RegularizationTask::update(const TaskInput&, TaskRows& out) const {
  out.e.setZero(6);
  out.J.setIdentity(6, 6);
  out.r.setZero(6);
  out.degenerate = false;
}

std::optional<VecX> RegularizationTask::quantity(const ServoScene&, const Pose& w_T_c, const Pose& w_T_lin) const {
  return VecX(se3_log(w_T_lin.inverse() * w_T_c));
}

}  // namespace vsing::servo
