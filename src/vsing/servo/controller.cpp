// The servo controller: builds the task stack and the inequalities at each step and solves.
#include "vsing/servo/controller.h"

#include <algorithm>
#include <cmath>

#include "vsing/config/schema.h"
#include "vsing/core/format_number.h"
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

void check_point_count(int n) {
  if (n < 3) throw Error("points: the servo needs at least three object points, found " + std::to_string(n));
  if (n > kMaxServoPoints)
    throw Error("points: the servo takes at most " + std::to_string(kMaxServoPoints) + " object points (the visual task's " +
                std::to_string(kMaxTaskRows) + " rows of L), found " + std::to_string(n));
}

void ControllerConfig::check() const {
  config::check_bounds(*this);
  if (!position.goal.allFinite()) throw InputError("", 0, "position.goal", "expected a finite point [x, y, z]");
  if (kind == ControllerKind::Weighted && regularization == 0 && has_constraints())
    throw InputError("", 0, "regularization", "the constrained QP needs regularization > 0 (a positive-definite Hessian)");
  if (kind == ControllerKind::Hierarchical && has_constraints())
    throw InputError("", 0, "kind", "the hierarchical controller takes no inequalities (velocity bounds, fov, lambda_min)");
  for (const auto& p : priorities)
    if (p != "visual" && p != "active_vision" && p != "position" && p != "regularization")
      throw InputError("", 0, "priorities", "unknown task '" + p + "': expected visual, active_vision, position or regularization");
}

Controller::Controller(ControllerConfig cfg, std::optional<Intrinsics> camera) : cfg_(std::move(cfg)) {
  cfg_.check();
  if (cfg_.fov.enabled && !camera) throw Error("the fov constraint needs the scenario's camera intrinsics");
  auto level_of = [&](const std::string& name) {
    const auto it = std::find(cfg_.priorities.begin(), cfg_.priorities.end(), name);
    return it == cfg_.priorities.end() ? static_cast<int>(cfg_.priorities.size())
                                       : static_cast<int>(it - cfg_.priorities.begin());
  };
  auto add = [&](std::unique_ptr<Task> t, double weight, double gain) {
    TaskEntry e;
    e.level = level_of(t->name());
    e.task = std::move(t);
    e.weight = weight;
    e.gain = gain;
    tasks_.push_back(std::move(e));
  };
  add(std::make_unique<VisualTask>(cfg_.visual.interaction), cfg_.visual.weight, cfg_.visual.gain);
  if (cfg_.active_vision.enabled) {
    av_index_ = static_cast<int>(tasks_.size());
    add(std::make_unique<ActiveVisionTask>(cfg_.active_vision.spec), cfg_.active_vision.weight, cfg_.active_vision.gain);
  }
  if (cfg_.position.enabled)
    add(std::make_unique<PositionTask>(cfg_.position.goal), cfg_.position.weight, cfg_.position.gain);
  if (cfg_.regularization > 0)
    add(std::make_unique<RegularizationTask>(), RegularizationTask::cost_weight(cfg_.regularization), 0.0);
  // The inequalities in a fixed order (bounds, field of view, λ_min): the QP's rows and hence its bytes.
  if (cfg_.velocity_bounds.enabled()) constraints_.push_back(std::make_unique<VelocityBounds>(cfg_.velocity_bounds));
  if (cfg_.fov.enabled) constraints_.push_back(std::make_unique<FovConstraint>(cfg_.fov, *camera));
  if (cfg_.lambda_min.enabled) constraints_.push_back(std::make_unique<LambdaMinConstraint>(cfg_.lambda_min));
  switch (cfg_.kind) {
    case ControllerKind::Weighted: eq19_.emplace(cfg_.has_constraints()); break;
    case ControllerKind::Hierarchical: hierarchical_.emplace(); break;
    case ControllerKind::Classical: break;
  }
}

int Controller::task_rows(const ServoScene& scene) const {
  int n = 0;
  for (const auto& t : tasks_) n += t.task->dim(scene);
  return n;
}

int Controller::constraint_rows(const ServoScene& scene) const {
  int n = 0;
  for (const auto& c : constraints_) n += c->dim(scene);
  return n;
}

void Controller::size_for(const ServoScene& scene) {
  check_point_count(static_cast<int>(scene.points.size()));
  for (const auto& t : tasks_)
    if (t.task->dim(scene) > kMaxTaskRows)  // no task exceeds the visual task's rows today: a guard for new ones
      throw Error(t.task->name() + ": " + std::to_string(t.task->dim(scene)) + " rows exceed the capacity of " +
                  std::to_string(kMaxTaskRows));
  stack_.reserve_constraints(constraint_rows(scene));
  sized_for_points_ = static_cast<int>(scene.points.size());
}

ControlStep Controller::step(const ServoScene& scene, const Pose& w_T_c, const Features& f, MatX6& L) {
  if (sized_for_points_ != static_cast<int>(scene.points.size())) size_for(scene);
  L.resize(2 * f.size(), 6);  // in place: no allocation once L has this size
  for (int i = 0; i < f.size(); ++i) L.middleRows<2>(2 * i) = interaction_point(f.xy[2 * i], f.xy[2 * i + 1], f.Z[i]);
  ControlStep out;
  if (cfg_.kind == ControllerKind::Classical) {
    out.v = classical_velocity(L, f.xy - scene.desired.xy, cfg_.visual.gain);
    out.solve.v = out.v;
    return out;
  }
  const TaskInput in{scene, w_T_c, f, L};
  stack_.clear();
  for (std::size_t k = 0; k < tasks_.size(); ++k) {
    TaskEntry& t = tasks_[k];
    t.task->update(in, t.gain, t.rows);
    double w = t.weight;
    if (static_cast<int>(k) == av_index_) {
      out.av_metric = t.rows.metric;
      out.av_degenerate = t.rows.degenerate;
      const AdaptiveWeight& ad = cfg_.active_vision.adaptive;
      if (ad.enabled) {
        const Metrics mt = compute_metrics(L, scene.s);
        w *= ad.factor(ad.on == AdaptiveQuantity::SigmaMin ? mt.sigma_min() : mt.lambda_min_F);
      }
      out.av_weight = w;
    }
    stack_.tasks.push_back({&t.rows, w, t.level});
  }
  for (const auto& c : constraints_) c->update(in, stack_);
  out.solve = eq19_ ? eq19_->solve(stack_) : hierarchical_->solve(stack_);
  out.v = out.solve.v;
  return out;
}

}  // namespace vsing::servo
