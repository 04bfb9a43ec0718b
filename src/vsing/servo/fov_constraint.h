// The field-of-view constraint: every image point stays inside the image (linearized), and its options.
#pragma once

#include "vsing/core/schema.h"
#include "vsing/core/camera.h"
#include "vsing/servo/constraint.h"

namespace vsing::servo {

/// The `fov` options: a margin in pixels and the gain γ of the linearized inequality.
struct FovOptions {
  bool enabled = false;
  double margin_px = 0.0;
  double gain = 5.0;
  template <class Self, class V>
  static void schema(Self& o, V& v) {
    v.number("margin_px", o.margin_px, config::at_least(0), "px", "distance kept from the image border");
    v.number("gain", o.gain, config::greater_than(0), "1/s", "γ of ẋ ≤ γ (x_max − x)");
  }
};

/// For each point i and each image border: ẋ_i = L_xi v ≤ γ (x_max − x_i), −ẋ_i ≤ γ (x_i − x_min), and the
/// same in y (4 rows per point), with the borders of Intrinsics::normalized_bounds(margin).
class FovConstraint : public Constraint {
 public:
  FovConstraint(const FovOptions& o, const Intrinsics& camera) : o_(o), bounds_(camera.normalized_bounds(o.margin_px)) {}
  std::string name() const override { return "fov"; }
  int dim(const ServoScene& scene) const override { return 4 * static_cast<int>(scene.points.size()); }
  void update(const TaskInput& in, TaskStack& stack) const override;
  VecX quantity(const ServoScene& scene, const Pose& w_T_c, const Pose& w_T_lin) const override;

 private:
  FovOptions o_;
  NormalizedBounds bounds_;
};

}  // namespace vsing::servo
