// Tests of vsing/servo/events: event kinds by name, the crossing time by linear interpolation, the field of
// view and convergence transitions.
#include "vsing/servo/events.h"

#include <gtest/gtest.h>

using namespace vsing;
using namespace vsing::servo;

TEST(Events, KindsRoundTripByName) {
  for (EventKind k : {EventKind::CylinderCrossing, EventKind::LeftFov, EventKind::EnteredFov, EventKind::Converged,
                      EventKind::LeftConvergence, EventKind::BehindCamera, EventKind::Nonfinite})
    EXPECT_EQ(parse_event_kind(to_string(k)), k);
  EXPECT_EQ(to_string(EventKind::CylinderCrossing), "cylinder_crossing");
  try {
    parse_event_kind("crash");
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("expected one of cylinder_crossing"), std::string::npos) << e.what();
  }
}

TEST(EventDetector, CrossingTimeIsInterpolatedAndFovAndConvergenceTransitionsAreLogged) {
  EventDetector ev(1, Intrinsics{}, 1e-3);
  // d goes from −0.01 (t = 0.1) to +0.03 (t = 0.2): zero at t = 0.1 + 0.1·0.01/0.04 = 0.125.
  ev.cylinder_distance(0.1, 0.1, -0.01);
  ev.cylinder_distance(0.2, 0.1, 0.03);
  ASSERT_EQ(ev.crossings(), 1);
  EXPECT_NEAR(ev.crossing_times()[0], 0.125, 1e-15);
  VecX xy(2);
  xy << 0.5, 0.0;  // u = 320 + 800·0.5 = 720 > 640: outside
  ev.field_of_view(0.3, xy);
  xy << 0.0, 0.0;
  ev.field_of_view(0.4, xy);
  EXPECT_EQ(ev.fov_exits(), 1);
  EXPECT_FALSE(ev.convergence(0.5, 2e-3));
  EXPECT_TRUE(ev.convergence(0.6, 5e-4));
  EXPECT_EQ(ev.convergence_time(), 0.6);
  EXPECT_FALSE(ev.convergence(0.7, 2e-3));
  EXPECT_EQ(ev.convergence_time(), -1);
  const auto& e = ev.events();
  ASSERT_EQ(e.size(), 5u);
  EXPECT_EQ(e[0].kind, EventKind::CylinderCrossing);
  EXPECT_EQ(e[1].kind, EventKind::LeftFov);
  EXPECT_EQ(e[2].kind, EventKind::EnteredFov);
  EXPECT_EQ(e[3].kind, EventKind::Converged);
  EXPECT_EQ(e[4].kind, EventKind::LeftConvergence);
}
