// NLopt polish of the 5 cylinder parameters: the residual Jacobian against central differences
// (check_jacobian), the chart's round trip, and recovery of known cylinders from exact and noisy samples.
#include "vsing/reconstruct/refine.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <random>

#include "support/check_jacobian.h"
#include "vsing/reconstruct/compare.h"

namespace vsing::reconstruct {
namespace {

Cylinder some_cylinder() {
  Cylinder c;
  c.center = Vec3(0.3, -1.2, 2.0);
  c.axis = Vec3(0.2, -0.4, 0.9).normalized();
  c.radius = 0.37;
  return c;
}

/// Points on (or, with noise σ, near) the cylinder over a height range of 2 r.
Points3 samples_on(const Cylinder& c, int n, double sigma, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(0, 1);
  std::normal_distribution<double> g(0, 1);
  const Vec3 e1 = c.axis.unitOrthogonal(), e2 = c.axis.cross(e1);
  Points3 p;
  for (int i = 0; i < n; ++i) {
    const double phi = 2 * M_PI * u(rng), h = 2 * c.radius * u(rng);
    const double r = c.radius + sigma * g(rng);
    p.push_back(c.center + h * c.axis + r * (std::cos(phi) * e1 + std::sin(phi) * e2));
  }
  return p;
}

TEST(CylinderChart, ResidualJacobianMatchesFiniteDifferences) {
  std::mt19937 rng(2);
  std::normal_distribution<double> g(0, 1);
  const Cylinder c = some_cylinder();
  const CylinderChart chart = CylinderChart::around(c);
  Points3 pts;
  for (int i = 0; i < 20; ++i) pts.push_back(c.center + Vec3(g(rng), g(rng), g(rng)));  // off the cylinder
  for (int trial = 0; trial < 5; ++trial) {
    Eigen::VectorXd x(5);
    x << 0.1 * g(rng), 0.1 * g(rng), 0.2 * g(rng), 0.2 * g(rng), 1 + 0.1 * g(rng);
    VecX r;
    Eigen::MatrixXd J;
    chart.residuals(pts, x.data(), r, &J);
    auto f = [&](const Eigen::VectorXd& y) {
      VecX ry;
      chart.residuals(pts, y.data(), ry);
      return Eigen::VectorXd(ry);
    };
    EXPECT_TRUE(test::check_jacobian("cylinder residuals", J, f, x));
  }
}

TEST(CylinderChart, InitialIsTheGuessAndRoundTrips) {
  const Cylinder c = some_cylinder();
  const CylinderChart chart = CylinderChart::around(c);
  double x[5];
  chart.initial(c, x);
  EXPECT_NEAR(x[0], 0, 1e-15);
  EXPECT_NEAR(x[2], 0, 1e-15);
  EXPECT_NEAR(x[4], 1, 1e-15);
  // Another cylinder expressed in this chart comes back as the same line and radius (axis flipped too).
  Cylinder d;
  d.center = c.center + Vec3(0.01, 0.02, -0.03);
  d.axis = -Vec3(0.21, -0.38, 0.9).normalized();
  d.radius = 0.4;
  chart.initial(d, x);
  const Cylinder back = chart.cylinder(x);
  const CylinderComparison cmp = compare_cylinders(back, d, d.center);
  EXPECT_LE(cmp.axis_angle_deg, 1e-12);
  EXPECT_LE(cmp.axis_offset, 1e-14);
  EXPECT_NEAR(back.radius, 0.4, 1e-15);
}

TEST(Polish, RecoversACylinderFromExactSamples) {
  std::mt19937 rng(4);
  const Cylinder c = some_cylinder();
  const Points3 pts = samples_on(c, 2000, 0.0, rng);
  Cylinder guess = c;  // 2° tilt, 5 % of r offset, 3 % radius
  guess.axis = (Eigen::AngleAxisd(2 * M_PI / 180, c.axis.unitOrthogonal()) * c.axis).normalized();
  guess.center += 0.05 * c.radius * c.axis.cross(c.axis.unitOrthogonal());
  guess.radius *= 1.03;
  const CylinderFit f = polish_cylinder(pts, guess);
  ASSERT_TRUE(f.found);
  const CylinderComparison cmp = compare_cylinders(f.cylinder, c, c.center);
  // Exact data: the minimum is the cylinder itself; LBFGS + SLSQP reach it to ~1e-10 (xtol 1e-14).
  EXPECT_LE(cmp.radius_rel, 1e-9);
  EXPECT_LE(cmp.axis_angle_deg, 1e-7);
  EXPECT_LE(cmp.axis_offset, 1e-9 * c.radius);
  EXPECT_EQ(f.inliers, 2000u);
  EXPECT_LE(f.rms, 1e-9 * c.radius);
}

TEST(Polish, NoisySamplesReachTheNoiseLevel) {
  std::mt19937 rng(9);
  const Cylinder c = some_cylinder();
  const double sigma = 1e-3 * c.radius;
  const Points3 pts = samples_on(c, 4000, sigma, rng);
  Cylinder guess = c;
  guess.radius *= 1.01;
  PolishOptions o;
  o.inlier_threshold = 0.05 * c.radius;  // ≈ 50 σ: every sample in the first round
  const CylinderFit f = polish_cylinder(pts, guess, o);
  ASSERT_TRUE(f.found);
  const CylinderComparison cmp = compare_cylinders(f.cylinder, c, c.center);
  // Least squares on N samples with noise σ: parameter errors ~ σ/√N ≈ 1.6e-5 r; 5× that as the bound.
  EXPECT_LE(cmp.radius_rel, 1e-4);
  EXPECT_LE(cmp.axis_offset, 1e-4 * c.radius);
  EXPECT_LE(cmp.axis_angle_deg, 0.01);
  EXPECT_NEAR(f.rms, sigma, 0.1 * sigma);  // 4-RMS rounds keep essentially all Gaussian samples
}

}  // namespace
}  // namespace vsing::reconstruct
