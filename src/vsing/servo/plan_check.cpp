// The servo plan's checks before it runs.
#include "vsing/servo/plan_check.h"

#include "vsing/config/scenario.h"
#include "vsing/core/projection.h"
#include "vsing/io/input_error.h"

namespace vsing::servo {

void check_experiment(const Experiment& ex, const Scenario& sc) {
  try {
    ex.sim.check();
    (void)make_scene(ex.sim);                 // the desired image (BehindCameraError)
    (void)observe(ex.w_T_start, sc.points);   // the start, at the simulator's depth limit
    if (ex.variants)
      for (const auto& vc : active_vision_variants(ex.sim.controller)) vc.check();
  } catch (const InputError& e) {
    if (!e.file().empty()) throw;
    // A check of the options (no file): at the experiment, under the option's key.
    throw InputError(sc.file.string(), 0, "servo.experiments." + ex.name + (e.field().empty() ? "" : "." + e.field()), e.message());
  } catch (const Error& e) {
    throw InputError(sc.file.string(), 0, "servo.experiments." + ex.name, e.what());
  }
}

void check_plan(const ServoPlan& plan, const Scenario& sc) {
  for (const auto& ex : plan.experiments) check_experiment(ex, sc);
}

}  // namespace vsing::servo
