// The visual servoing task of eq. (6) and its options.
#pragma once

#include "vsing/core/schema.h"
#include "vsing/servo/task.h"

namespace vsing::servo {

/// Which L the visual task uses (ViSP's vpServo::CURRENT / DESIRED / MEAN).
enum class InteractionAt { Current, Desired, Mean };
InteractionAt parse_interaction_at(const std::string& name);
std::string to_string(InteractionAt a);
inline config::Choices<InteractionAt> interaction_choices() {
  return config::choices<InteractionAt>({InteractionAt::Current, InteractionAt::Desired, InteractionAt::Mean}, &to_string,
                                        &parse_interaction_at);
}

/// The `visual` options of a controller: w_vs and λ of eq. (6) and (19), and which L.
struct VisualOptions {
  double weight = 1.0, gain = 1.0;
  InteractionAt interaction = InteractionAt::Current;
  template <class Self, class V>
  static void schema(Self& o, V& v) {
    v.number("weight", o.weight, config::at_least(0), "", "w_vs, the visual task's weight in eq. (19)");
    v.number("gain", o.gain, config::at_least(0), "1/s", "λ of eq. (6)");
    v.choice("interaction", o.interaction, interaction_choices(),
             "which L: at the current features, the desired ones, or their mean (ViSP's CURRENT, DESIRED, MEAN)");
  }
};

/// Eq. (6): e = p − p*, J = L (at current, desired or mean features), r = −λ e.
class VisualTask : public Task {
 public:
  explicit VisualTask(InteractionAt at = InteractionAt::Current) : at_(at) {}
  std::string name() const override { return "visual"; }
  int dim(const ServoScene& scene) const override { return 2 * static_cast<int>(scene.points.size()); }
  void update(const TaskInput& in, double gain, TaskRows& out) const override;
  std::optional<VecX> quantity(const ServoScene& scene, const Pose& w_T_c, const Pose& w_T_lin) const override;

 private:
  InteractionAt at_;
};

}  // namespace vsing::servo
