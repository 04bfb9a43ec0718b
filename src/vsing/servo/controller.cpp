// The servo controller: builds the task stack and the inequalities at each step and solves.
#include "vsing/servo/controller.h"

#include <algorithm>
#include <cmath>

#include "vsing/core/interaction.h"
#include "vsing/core/metrics.h"

namespace vsing::servo {

ControllerKind parse_controller_kind(const std::string& name) {
  if (name == "weighted") return ControllerKind::Weighted;
  if (name == "hierarchical") return ControllerKind::Hierarchical;
  if (name == "classical") return ControllerKind::Classical;
  throw Error("unknown controller kind '" + name + "': expected one of weighted, hierarchical, classical");
}
std::string to_string(ControllerKind k) {
  switch (k) {
    case ControllerKind::Weighted: return "weighted";
    case ControllerKind::Hierarchical: return "hierarchical";
    case ControllerKind::Classical: return "classical";
  }
  return "?";
}

namespace {
void require_nonneg(double x, const std::string& what) {
  if (!(x >= 0) || !std::isfinite(x)) throw Error(what + " must be a finite number >= 0, found " + std::to_string(x));
}
void require_pos(double x, const std::string& what) {
  if (!(x > 0) || !std::isfinite(x)) throw Error(what + " must be a finite number > 0, found " + std::to_string(x));
}
}  // namespace

void ControllerConfig::validate() const {
  require_nonneg(vs_weight, "visual.weight");
  require_nonneg(vs_gain, "visual.gain");
  require_nonneg(av_weight, "active_vision.weight");
  require_nonneg(av_gain, "active_vision.gain");
  require_pos(av.metric.softmin_tau, "active_vision.softmin_tau");
  require_nonneg(pos_weight, "position.weight");
  require_nonneg(pos_gain, "position.gain");
  require_nonneg(regularization, "regularization");
  if (v_max_linear) require_pos(*v_max_linear, "velocity_bounds.linear");
  if (v_max_angular) require_pos(*v_max_angular, "velocity_bounds.angular");
  require_nonneg(fov_margin_px, "fov.margin_px");
  require_pos(fov_gain, "fov.gain");
  require_nonneg(lambda_min_eps, "lambda_min.epsilon");
  require_pos(lambda_min_gain, "lambda_min.gain");
  if (av_adaptive.enabled) {
    if (av_adaptive.on != "sigma_min" && av_adaptive.on != "lambda_min")
      throw Error("active_vision.adaptive.on must be sigma_min or lambda_min, found '" + av_adaptive.on + "'");
    require_pos(av_adaptive.threshold, "active_vision.adaptive.threshold");
    require_pos(av_adaptive.power, "active_vision.adaptive.power");
    if (!(av_adaptive.max_factor >= 1)) throw Error("active_vision.adaptive.max_factor must be >= 1");
  }
  if (kind == ControllerKind::Weighted && regularization == 0 && has_constraints())
    throw Error("the constrained QP needs regularization > 0 (a positive-definite Hessian)");
  if (kind == ControllerKind::Hierarchical && has_constraints())
    throw Error("the hierarchical controller takes no inequalities (velocity bounds, fov, lambda_min)");
  for (const auto& p : priorities)
    if (p != "visual" && p != "active_vision" && p != "position" && p != "regularization")
      throw Error("unknown task '" + p + "' in priorities: expected visual, active_vision, position, regularization");
}

Controller::Controller(ControllerConfig cfg, std::optional<Intrinsics> camera)
    : cfg_(std::move(cfg)), camera_(camera) {
  cfg_.validate();
  if (cfg_.fov && !camera_) throw Error("the fov constraint needs the scenario's camera intrinsics");
  auto level_of = [&](const std::string& name) {
    const auto it = std::find(cfg_.priorities.begin(), cfg_.priorities.end(), name);
    return it == cfg_.priorities.end() ? static_cast<int>(cfg_.priorities.size())
                                       : static_cast<int>(it - cfg_.priorities.begin());
  };
  tasks_.push_back(std::make_unique<VisualTask>(cfg_.vs_weight, cfg_.vs_gain, cfg_.vs_interaction));
  levels_.push_back(level_of("visual"));
  if (cfg_.active_vision) {
    av_index_ = static_cast<int>(tasks_.size());
    tasks_.push_back(std::make_unique<ActiveVisionTask>(cfg_.av_weight, cfg_.av_gain, cfg_.av));
    levels_.push_back(level_of("active_vision"));
  }
  if (cfg_.position) {
    tasks_.push_back(std::make_unique<PositionTask>(cfg_.pos_weight, cfg_.pos_gain, cfg_.pos_goal));
    levels_.push_back(level_of("position"));
  }
  if (cfg_.regularization > 0) {
    tasks_.push_back(std::make_unique<RegularizationTask>(cfg_.regularization));
    levels_.push_back(level_of("regularization"));
  }
  rows_.resize(tasks_.size());
  switch (cfg_.kind) {
    case ControllerKind::Weighted:
      if (cfg_.has_constraints()) solver_ = std::make_unique<ActiveSetSolver>();
      else solver_ = std::make_unique<WeightedLeastSquares>();
      break;
    case ControllerKind::Hierarchical: solver_ = std::make_unique<HierarchicalSolver>(); break;
    case ControllerKind::Classical: break;
  }
}

ControlStep Controller::step(const ServoScene& scene, const Pose& w_T_c, const Features& f, MatX6& L) {
  L.resize(2 * f.size(), 6);  // in place: no allocation once L has this size
  for (int i = 0; i < f.size(); ++i) L.middleRows<2>(2 * i) = interaction_point(f.xy[2 * i], f.xy[2 * i + 1], f.Z[i]);
  ControlStep out;
  if (cfg_.kind == ControllerKind::Classical) {
    out.v = classical_velocity(L, f.xy - scene.desired.xy, cfg_.vs_gain);
    out.solve.v = out.v;
    return out;
  }
  const TaskInput in{scene, w_T_c, f, L};
  stack_.clear();
  for (std::size_t k = 0; k < tasks_.size(); ++k) {
    tasks_[k]->update(in, rows_[k]);
    double w = cost_weight(*tasks_[k]);
    if (static_cast<int>(k) == av_index_) {
      out.av_metric = rows_[k].metric;
      out.av_degenerate = rows_[k].degenerate;
      if (cfg_.av_adaptive.enabled) {
        double q;
        if (cfg_.av_adaptive.on == "sigma_min") {
          q = compute_metrics(L, scene.s).sigma_min();
        } else {
          q = compute_metrics(L, scene.s).lambda_min_F;
        }
        const double ratio = q > 0 ? cfg_.av_adaptive.threshold / q : cfg_.av_adaptive.max_factor;
        w *= std::clamp(std::pow(ratio, cfg_.av_adaptive.power), 1.0, cfg_.av_adaptive.max_factor);
      }
      out.av_weight = w;
    }
    stack_.tasks.push_back({&rows_[k], w, levels_[k]});
  }
  // Inequalities.
  if (cfg_.v_max_linear || cfg_.v_max_angular) {
    for (int i = 0; i < 6; ++i) {
      const std::optional<double>& bound = i < 3 ? cfg_.v_max_linear : cfg_.v_max_angular;
      if (!bound) continue;
      Row6 a = Row6::Zero();
      a[i] = 1.0;
      stack_.add_constraint(a, *bound);
      stack_.add_constraint(-a, *bound);
    }
  }
  if (cfg_.fov) {
    const Intrinsics& k = *camera_;
    const double m = cfg_.fov_margin_px;
    const double x_lo = (m - k.u0) / k.fx, x_hi = (k.width - m - k.u0) / k.fx;
    const double y_lo = (m - k.v0) / k.fy, y_hi = (k.height - m - k.v0) / k.fy;
    const double g = cfg_.fov_gain;
    for (int i = 0; i < f.size(); ++i) {
      const double x = f.xy[2 * i], y = f.xy[2 * i + 1];
      stack_.add_constraint(L.row(2 * i), g * (x_hi - x));
      stack_.add_constraint(-L.row(2 * i), g * (x - x_lo));
      stack_.add_constraint(L.row(2 * i + 1), g * (y_hi - y));
      stack_.add_constraint(-L.row(2 * i + 1), g * (y - y_lo));
    }
  }
  if (cfg_.lambda_min_constraint) {
    metric_gradient(f, scene.s, {MetricKind::LambdaMin, 0.05}, lmin_grad_, &lmin_warm_);
    const MetricGradient& g = lmin_grad_;
    if (g.d_v_full.allFinite() && std::isfinite(g.value))
      stack_.add_constraint(-g.d_v_full, cfg_.lambda_min_gain * (g.value - cfg_.lambda_min_eps));
  }
  out.solve = solver_->solve(stack_);
  out.v = out.solve.v;
  return out;
}

}  // namespace vsing::servo
