// Tests of vsing/core/metric_gradient: every metric's derivatives against central differences, eq. (13) and
// (14) of the paper in closed form against the general code, and the size of the depth term.
#include "vsing/core/metric_gradient.h"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <random>

#include "support/check_jacobian.h"
#include "support/random_scene.h"
#include "vsing/core/fisher.h"
#include "vsing/core/interaction.h"

using namespace vsing;

namespace {
const MetricKind kAll[] = {MetricKind::Trace, MetricKind::Det, MetricKind::LogDet, MetricKind::LambdaMin,
                           MetricKind::SoftMin};

// Eq. (13), transcribed term by term.
double eq13(double x, double y, double Z, double sx, double sy) {
  const double sx2 = sx * sx, sy2 = sy * sy, Z2 = Z * Z;
  return y * y / (sy2 * Z2) + x * x / (sx2 * Z2) + 1 / (sy2 * Z2) + 1 / (sx2 * Z2) + (y * y + 1) * (y * y + 1) / sy2 +
         x * x * y * y / sy2 + x * x * y * y / sx2 + y * y / sx2 + (-x * x - 1) * (-x * x - 1) / sx2 + x * x / sy2;
}
// Eq. (14), transcribed term by term.
Eigen::RowVector2d eq14(double x, double y, double Z, double sx, double sy) {
  const double sx2 = sx * sx, sy2 = sy * sy, Z2 = Z * Z;
  return Eigen::RowVector2d(
      2 * x / (sx2 * Z2) + 2 * x * y * y / sy2 + 2 * x * y * y / sx2 - 4 * x * (-x * x - 1) / sx2 + 2 * x / sy2,
      2 * y / (sy2 * Z2) + 4 * y * (y * y + 1) / sy2 + 2 * x * x * y / sy2 + 2 * x * x * y / sx2 + 2 * y / sx2);
}

Features features_from(const Eigen::VectorXd& xy, const Eigen::VectorXd& Z) {
  Features f;
  f.xy = xy;
  f.Z = Z;
  return f;
}
}  // namespace

TEST(MetricGradient, Eq13And14MatchTheGeneralCodeForOnePoint) {
  const double x = 0.12, y = -0.07, Z = 0.8, sx = 0.5, sy = 2.0;
  Features f = features_from(Eigen::Vector2d(x, y), Eigen::VectorXd::Constant(1, Z));
  NoiseModel nm;
  nm.sigma_x = VecX::Constant(1, sx);
  nm.sigma_y = VecX::Constant(1, sy);
  const MetricGradient g = metric_gradient(f, nm.information_diagonal(), {MetricKind::Trace});
  EXPECT_NEAR(g.value, eq13(x, y, Z, sx, sy), 1e-13 * g.value);
  const Eigen::RowVector2d L_F = eq14(x, y, Z, sx, sy);
  EXPECT_NEAR(g.d_image[0], L_F[0], 1e-12 * L_F.norm());
  EXPECT_NEAR(g.d_image[1], L_F[1], 1e-12 * L_F.norm());
}

TEST(MetricGradient, AllDerivativesMatchFiniteDifferences) {
  std::mt19937 rng(21);
  for (int trial = 0; trial < 6; ++trial) {
    const Points3 pts = test::random_triangle(rng);
    Pose p = test::random_view(rng, pts);
    // Central differences of log det (≈ 2 log d) have a truncation error h²/(3d²) relative to the
    // derivative at distance d from the cylinder: keep d > 0.1 r so that h = ε^⅓ gives < 1e-7.
    while (std::abs(singularity_cylinder(pts).signed_distance(p.w_c)) < 0.1 * singularity_cylinder(pts).radius)
      p = test::random_view(rng, pts);
    const Features f = observe(p, pts);
    Vec6 s;
    s << 1, 2, 0.5, 1, 3, 1;
    for (MetricKind kind : kAll) {
      MetricSpec spec{kind, 0.05};
      const MetricGradient g = metric_gradient(f, VecX(s), spec);
      const std::string name = to_string(kind) + " trial " + std::to_string(trial);
      // ∂m/∂(x, y) with depths held.
      auto fm_img = [&](const Eigen::VectorXd& xy) -> Eigen::VectorXd {
        return Eigen::VectorXd::Constant(1, metric_value(features_from(xy, f.Z), VecX(s), spec));
      };
      EXPECT_TRUE(test::check_jacobian("d_image " + name, g.d_image, fm_img, f.xy));
      auto fm_z = [&](const Eigen::VectorXd& Z) -> Eigen::VectorXd {
        return Eigen::VectorXd::Constant(1, metric_value(features_from(f.xy, Z), VecX(s), spec));
      };
      // Moving one depth alone leaves the pose manifold: det L as a function of Z1 has a root close to
      // the true depth when the camera is within a fraction of r of the cylinder (here down to 0.1 r), so
      // log det is strongly curved in Z. A step of 1e-7 Z keeps the truncation error below 1e-8 relative
      // (measured: the difference quotient is converged to 6 digits from h = 1e-6 on).
      EXPECT_TRUE(test::check_jacobian("d_depth " + name, g.d_depth, fm_z, f.Z, 1e-6, 1e-7 * f.Z.minCoeff()));
      // Full derivative: the metric under a small camera motion w_T_c · exp([v]).
      auto fm_v = [&](const Eigen::VectorXd& v) -> Eigen::VectorXd {
        return Eigen::VectorXd::Constant(1, metric_value(observe(p.moved(Vec6(v), 1.0), pts), VecX(s), spec));
      };
      EXPECT_TRUE(test::check_jacobian("d_v_full " + name, g.d_v_full, fm_v, Eigen::VectorXd::Zero(6)));
      // Eq. (15): L_F L.
      EXPECT_LT((g.d_v_paper - g.d_image * interaction_matrix(f)).norm(), 1e-12 * (1 + g.d_v_paper.norm()));
    }
  }
}

TEST(MetricGradient, TheDepthTermDominatesTheTraceDerivative) {
  // Shared notes: for the trace, the full derivative is 15–35× larger than eq. (15) at ordinary poses.
  const Points3 pts = {Vec3(0.1, 0, 0), Vec3(-0.05, 0.08, 0), Vec3(-0.07, -0.06, 0)};
  const Pose p = look_at(Vec3(0.05, 0.03, 0.5), Vec3::Zero());
  const MetricGradient g = metric_gradient(observe(p, pts), VecX::Ones(6), {MetricKind::Trace});
  const double ratio = g.d_v_full.norm() / g.d_v_paper.norm();
  EXPECT_GT(ratio, 5.0);
  EXPECT_LT(ratio, 100.0);
}

TEST(MetricGradient, ValuesAgreeWithTheStableMetrics) {
  const Points3 pts = {Vec3(0.1, 0, 0), Vec3(-0.05, 0.08, 0), Vec3(-0.07, -0.06, 0)};
  const Pose p = look_at(Vec3(0.2, 0.1, 0.5), Vec3::Zero());
  const Features f = observe(p, pts);
  const Mat6 F = fisher_information(interaction_matrix(f), VecX::Ones(6));
  Eigen::SelfAdjointEigenSolver<Mat6> es(F);
  EXPECT_NEAR(metric_value(f, VecX::Ones(6), {MetricKind::Det}), F.determinant(), 1e-9 * F.determinant());
  EXPECT_NEAR(metric_value(f, VecX::Ones(6), {MetricKind::LambdaMin}), es.eigenvalues()[0], 1e-9);
  const double sm = metric_value(f, VecX::Ones(6), {MetricKind::SoftMin, 1e-3});
  EXPECT_LE(sm, es.eigenvalues()[0] + 1e-15);                     // soft-min is a lower bound
  EXPECT_GT(sm, es.eigenvalues()[0] - 1e-3 * std::log(6.0) - 1e-15);  // within τ log n
}

TEST(MetricGradient, DetGradientStaysFiniteOnTheCylinder) {
  const Points3 pts = {Vec3(0.1, 0, 0), Vec3(-0.05, 0.08, 0), Vec3(-0.07, -0.06, 0)};
  const Pose p = look_at(test::centre_at_distance(pts, 0.0, 0.5, 0.4), Vec3::Zero());
  for (MetricKind kind : {MetricKind::Trace, MetricKind::Det, MetricKind::LambdaMin, MetricKind::SoftMin}) {
    const MetricGradient g = metric_gradient(observe(p, pts), VecX::Ones(6), {kind});
    EXPECT_TRUE(g.d_v_full.allFinite()) << to_string(kind);
    EXPECT_TRUE(std::isfinite(g.value)) << to_string(kind);
  }
}

TEST(MetricGradient, ParseMetricNames) {
  EXPECT_EQ(parse_metric("lambda_min"), MetricKind::LambdaMin);
  for (MetricKind k : kAll) EXPECT_EQ(parse_metric(to_string(k)), k);
  try {
    parse_metric("trace_F");
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("expected one of"), std::string::npos);
  }
}

// The warm-started smallest eigenpair (shifted inverse iteration) against the full SelfAdjointEigenSolver, along
// a path of poses that approaches the cylinder and crosses it (λ_min → 0), plus near-double spectra. Tolerances:
// both are backward stable, so λ agrees to a few ε·‖F‖ absolutely (64 ε‖F‖ stated), and G = u uᵀ to
// ~ε‖F‖/gap (1e-9 stated, gaps here ≥ 1e-5 ‖F‖).
TEST(MetricGradient, WarmStartedLambdaMinMatchesTheFullEigenSolver) {
  std::mt19937 rng(5);
  const Points3 pts = test::random_triangle(rng);
  const Cylinder cyl = singularity_cylinder(pts);
  const Vec3 target = (pts[0] + pts[1] + pts[2]) / 3.0;
  Vec6 s;
  s << 1, 2, 0.5, 1, 3, 1;
  EigenWarmStart warm;
  MetricGradient gw;
  double worst_value = 0, worst_G = 0, worst_dv = 0, max_dv = 0;
  for (int k = 0; k <= 400; ++k) {
    // Signed distance from +0.5 r to -0.5 r across the surface, the centre height and azimuth drifting.
    const double d = cyl.radius * (0.5 - k / 400.0);
    const Pose p = look_at(test::centre_at_distance(pts, d, 0.5 + 0.001 * k, 0.3 + 0.002 * k), target);
    const Features f = observe(p, pts);
    metric_gradient(f, VecX(s), {MetricKind::LambdaMin}, gw, &warm);
    const MetricGradient gc = metric_gradient(f, VecX(s), {MetricKind::LambdaMin});
    const Mat6 F = fisher_information(interaction_matrix(f), VecX(s));
    Eigen::SelfAdjointEigenSolver<Mat6> es(F);
    const double scale = F.cwiseAbs().maxCoeff();
    worst_value = std::max(worst_value, std::abs(gw.value - gc.value) / scale);
    const Vec6 u = es.eigenvectors().col(0);
    Vec6 uw;
    double lw;
    EigenWarmStart probe = warm;  // the eigenvector the warm path used at this pose
    smallest_eigenpair(F, probe, lw, uw);
    worst_G = std::max(worst_G, (uw * uw.transpose() - u * u.transpose()).norm());
    // d_v_full vanishes on the cylinder (λ_min ~ d²): compare to its largest size along the path.
    worst_dv = std::max(worst_dv, (gw.d_v_full - gc.d_v_full).norm());
    max_dv = std::max(max_dv, gc.d_v_full.norm());
  }
  EXPECT_LT(worst_value, 64 * std::numeric_limits<double>::epsilon());
  EXPECT_LT(worst_G, 1e-9);
  EXPECT_LT(worst_dv, 1e-9 * max_dv);
  // Along a smooth path almost every call is answered warm (the first is always a full solve).
  EXPECT_GE(warm.full_solves, 1);
  EXPECT_GT(warm.warm_solves, 390);
}

TEST(MetricGradient, WarmStartFallsBackOnNearDoubleAndWrongStarts) {
  // A near-double smallest eigenvalue (gap 1e-12 relative): the inverse iteration cannot separate the pair
  // within 8 steps, or its check catches the pair; either way λ is right and u lies in the pair's plane.
  Mat6 Q = Mat6::Identity();
  {
    std::mt19937 rng(3);
    std::normal_distribution<double> g;
    Mat6 M;
    for (int i = 0; i < 36; ++i) M(i) = g(rng);
    Q = Eigen::HouseholderQR<Mat6>(M).householderQ();
  }
  Vec6 lam;
  lam << 1.0, 1.0 + 1e-12, 3, 4, 5, 6;
  const Mat6 F = Q * lam.asDiagonal() * Q.transpose();
  EigenWarmStart w;
  w.valid = true;
  w.u = (Q.col(0) + Q.col(1) + Q.col(3)).normalized();
  double l;
  Vec6 u;
  smallest_eigenpair(F, w, l, u);
  EXPECT_NEAR(l, 1.0, 64 * std::numeric_limits<double>::epsilon() * 6);
  EXPECT_NEAR(u.dot(Q.col(0)) * u.dot(Q.col(0)) + u.dot(Q.col(1)) * u.dot(Q.col(1)), 1.0, 1e-9);
  // A start along the largest eigenvector (an eigenvalue crossing): still the smallest pair, not the start's.
  lam << 0.5, 2, 3, 4, 5, 6;
  const Mat6 F2 = Q * lam.asDiagonal() * Q.transpose();
  w.valid = true;
  w.u = Q.col(5);
  smallest_eigenpair(F2, w, l, u);
  EXPECT_NEAR(l, 0.5, 1e-13);
  EXPECT_NEAR(std::abs(u.dot(Q.col(0))), 1.0, 1e-12);
  // A singular F (on the cylinder λ_min = 0): finite, clamped at 0 like the full path.
  lam << 0.0, 2, 3, 4, 5, 6;
  const Mat6 F3 = Q * lam.asDiagonal() * Q.transpose();
  w.valid = true;
  w.u = (Q.col(0) + 1e-3 * Q.col(2)).normalized();
  smallest_eigenpair(F3, w, l, u);
  EXPECT_GE(l, 0.0);
  EXPECT_LT(l, 1e-14);
  EXPECT_NEAR(std::abs(u.dot(Q.col(0))), 1.0, 1e-12);
}
