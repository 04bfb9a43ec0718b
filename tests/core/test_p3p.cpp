// Tests of vsing/core/p3p: every P3P solution reproduces the image and the true pose is among them.
#include "vsing/core/p3p.h"

#include <gtest/gtest.h>

#include <random>

#include "support/random_scene.h"

using namespace vsing;

TEST(P3P, FindsThePoseOfItsOwnImageAmongAtMostFour) {
  std::mt19937 rng(8);
  for (int trial = 0; trial < 200; ++trial) {
    const Points3 pts = test::random_triangle(rng);
    const Pose p = test::random_view(rng, pts);
    const Features f = observe(p, pts);
    const auto sols = p3p_solutions(pts, f.xy);
    ASSERT_GE(sols.size(), 1u);
    ASSERT_LE(sols.size(), 4u);
    double best = 1e9;
    for (const auto& s : sols) {
      // Every solution reproduces the image (the definition of a P3P solution).
      EXPECT_LT((observe(s, pts).xy - f.xy).norm(), 1e-8);
      best = std::min(best, (s.w_c - p.w_c).norm() + (s.w_R_c - p.w_R_c).norm());
    }
    EXPECT_LT(best, 1e-7) << "trial " << trial;
  }
}

TEST(P3P, AbsoluteOrientationRecoversARigidMotion) {
  std::mt19937 rng(9);
  const Points3 w = {Vec3(0.1, 0, 0), Vec3(-0.05, 0.08, 0), Vec3(-0.07, -0.06, 0.02)};
  const Pose p = test::random_view(rng, w);
  Points3 c;
  for (const auto& x : w) c.push_back(p.w_R_c.transpose() * (x - p.w_c));
  const Pose q = absolute_orientation(c, w);
  EXPECT_LT((q.w_c - p.w_c).norm(), 1e-12);
  EXPECT_LT((q.w_R_c - p.w_R_c).norm(), 1e-12);
}
