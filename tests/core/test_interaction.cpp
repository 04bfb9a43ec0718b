// Tests of vsing/core/interaction: eq. (4) by hand and against finite differences of the projection under
// a camera motion, and the depth-rate row.
#include "vsing/core/interaction.h"

#include <gtest/gtest.h>

#include <random>

#include "support/check_jacobian.h"

using namespace vsing;

TEST(Interaction, HandValuesAtTheImageCentre) {
  // (x, y, Z) = (0, 0, 2): eq. (4) gives [−½ 0 0 0 −1 0; 0 −½ 0 1 0 0].
  Mat26 expected;
  expected << -0.5, 0, 0, 0, -1, 0, 0, -0.5, 0, 1, 0, 0;
  EXPECT_EQ((interaction_point(0, 0, 2) - expected).norm(), 0.0);
}

TEST(Interaction, HandValuesOffCentre) {
  // (x, y, Z) = (0.1, −0.2, 0.5): xy = −0.02, 1+x² = 1.01, 1+y² = 1.04.
  Mat26 expected;
  expected << -2, 0, 0.2, -0.02, -1.01, -0.2, 0, -2, -0.4, 1.04, 0.02, -0.1;
  EXPECT_LT((interaction_point(0.1, -0.2, 0.5) - expected).norm(), 1e-15);
}

TEST(Interaction, StackedMatchesFiniteDifferencesOfTheImageUnderMotion) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-0.15, 0.15);
  for (int n : {1, 3, 5}) {
    Points3 pts;
    for (int i = 0; i < n; ++i) pts.emplace_back(u(rng), u(rng), 0.3 * u(rng));
    const Pose p = look_at(Vec3(0.2, -0.1, 0.6), Vec3::Zero(), 0.3);
    const Features f = observe(p, pts);
    const MatX6 L = interaction_matrix(f);
    ASSERT_EQ(L.rows(), 2 * n);
    auto img = [&](const Eigen::VectorXd& v) -> Eigen::VectorXd { return observe(p.moved(Vec6(v), 1.0), pts).xy; };
    EXPECT_TRUE(test::check_jacobian("L (n=" + std::to_string(n) + ")", L, img, Eigen::VectorXd::Zero(6)));
    // Depth rows: Ż = L_Z v.
    MatX6 LZ(n, 6);
    for (int i = 0; i < n; ++i) LZ.row(i) = depth_interaction(f.xy[2 * i], f.xy[2 * i + 1], f.Z[i]);
    auto dep = [&](const Eigen::VectorXd& v) -> Eigen::VectorXd { return observe(p.moved(Vec6(v), 1.0), pts).Z; };
    EXPECT_TRUE(test::check_jacobian("L_Z", LZ, dep, Eigen::VectorXd::Zero(6)));
    if (n == 3) {
      EXPECT_EQ((interaction_matrix3(f) - L).norm(), 0.0);
    }
  }
}

TEST(Interaction, RowOrderIsX1Y1X2Y2) {
  const Points3 pts = {Vec3(0.1, 0, 0), Vec3(0, 0.1, 0), Vec3(-0.1, -0.05, 0)};
  const Features f = observe(look_at(Vec3(0, 0, 1), Vec3::Zero()), pts);
  const MatX6 L = interaction_matrix(f);
  for (int i = 0; i < 3; ++i)
    EXPECT_EQ((L.middleRows<2>(2 * i) - interaction_point(f.xy[2 * i], f.xy[2 * i + 1], f.Z[i])).norm(), 0.0);
}
