// The active-vision task (eq. 16) and the adaptive weight.
#include "vsing/servo/active_vision_task.h"

#include <algorithm>
#include <cmath>

#include "vsing/core/format_number.h"

namespace vsing::servo {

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

AdaptiveQuantity parse_adaptive_quantity(const std::string& name) {
  if (name == "sigma_min") return AdaptiveQuantity::SigmaMin;
  if (name == "lambda_min") return AdaptiveQuantity::LambdaMin;
  throw Error("expected sigma_min or lambda_min, found '" + name + "'");
}
std::string to_string(AdaptiveQuantity q) { return q == AdaptiveQuantity::SigmaMin ? "sigma_min" : "lambda_min"; }

double AdaptiveWeight::factor(double q) const {
  const double ratio = q > 0 ? threshold / q : max_factor;
  return std::clamp(std::pow(ratio, power), 1.0, max_factor);
}

namespace {
bool uses_log_value(const ActiveVisionSpec& s) {
  return s.normalization == MetricNormalization::LogRate && s.metric.kind != MetricKind::LogDet;
}
}  // namespace

void ActiveVisionTask::update(const TaskInput& in, double gain, TaskRows& out) const {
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
    rate = gain * am;
  } else if (spec_.metric.kind == MetricKind::LogDet) {
    rate = gain;
  } else {
    d /= am;
    rate = gain;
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

}  // namespace vsing::servo
