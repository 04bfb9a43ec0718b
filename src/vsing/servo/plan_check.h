// The checks of a servo plan before anything runs or is written: each experiment's simulation settings, its
// scene (the desired image), its start (every point in front of the camera at the simulator's depth limit)
// and, when it has them, its active-vision variants. `vsing servo`, the servo stage of `vsing run` and
// vsing.servo make the same checks through these two functions, so the same bad experiment is the same
// InputError (and text) in all three.
#pragma once

#include "vsing/servo/config.h"

namespace vsing::servo {

/// Throws InputError(sc.file, 0, "servo.experiments.<name>", what is wrong) when experiment `ex` cannot run;
/// an InputError of the checks themselves (a setting's own field) propagates as it is.
void check_experiment(const Experiment& ex, const Scenario& sc);

/// check_experiment of every experiment of the plan, in its order (the first bad one is reported).
void check_plan(const ServoPlan& plan, const Scenario& sc);

}  // namespace vsing::servo
