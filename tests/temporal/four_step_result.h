// A hand-made four-step temporal result whose extremes, crossings and Monte Carlo means a reader can check:
// step 1 is on the cylinder (single image infinite), steps 2–3 are near it. Shared by test_report.cpp and
// test_report_json.cpp.
#pragma once

#include <limits>

#include "vsing/temporal/report.h"

namespace vsing::temporal::test {
inline constexpr double kInf = std::numeric_limits<double>::infinity();

inline TemporalResult four_steps(bool with_mc) {
  TemporalResult r;
  r.N = 4;
  r.t = {0, 1, 2, 3};
  r.cyl_distance = {0.5, 0.0, -0.05, -0.3};
  r.centre.assign(4, Vec3::Zero());
  r.observed.assign(4, 1);
  r.single = {{2, 1, 1.5}, {kInf, kInf, kInf}, {8, 1, 6}, {3, 1, 2}};
  r.batch = {{1, 1, 0.5}, {2, 1, 1}, {2, 1, 1.5}, {1, 1, 0.75}};
  r.filter = r.batch;
  r.window = r.batch;
  r.crossings = {1};
  r.factor_nonzeros = 123;
  if (with_mc) {
    r.mc = {{1.1, 0, 0}, {2.0, 0, 0}, {2.4, 0, 0}, {0.9, 0, 0}};
    r.mc_failed = 2;
  }
  r.seconds_factor = 0.5;
  return r;
}

inline TemporalOptions options() {
  TemporalOptions o;
  o.prior.kind = MotionPrior::ConstantVelocity;
  o.prior.q_trans = 1e-4, o.prior.q_rot = 2e-4;
  o.window = 3;
  o.monte_carlo = 50;
  o.seed = 7;
  return o;
}
}  // namespace vsing::temporal::test
