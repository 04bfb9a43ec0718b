// The visual servoing task (eq. 6).
#include "vsing/servo/visual_task.h"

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

void VisualTask::update(const TaskInput& in, double gain, TaskRows& out) const {
  out.e = in.f.xy - in.scene.desired.xy;
  switch (at_) {
    case InteractionAt::Current: out.J = in.L; break;
    case InteractionAt::Desired: out.J = interaction_matrix(in.scene.desired); break;
    case InteractionAt::Mean: out.J = 0.5 * (in.L + interaction_matrix(in.scene.desired)); break;
  }
  out.r = -gain * out.e;
  out.degenerate = false;
}

std::optional<VecX> VisualTask::quantity(const ServoScene& scene, const Pose& w_T_c, const Pose&) const {
  if (at_ != InteractionAt::Current) return std::nullopt;
  return observe(w_T_c, scene.points).xy;
}

}  // namespace vsing::servo
