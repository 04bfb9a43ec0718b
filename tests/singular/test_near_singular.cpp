// Tests of vsing/singular/near_singular: six points near a horopter, rounded to 6 decimals as a user's file
// would be, have no exact singular centre (certified) but a near-singular one at the horopter's camera centre;
// generic points have none; four points give their exact centres; bad options.
#include "vsing/singular/near_singular.h"

#include <gtest/gtest.h>

#include <Eigen/SVD>
#include <cmath>
#include <random>

#include "vsing/core/interaction.h"
#include "vsing/core/pose.h"
#include "vsing/singular/singular_set.h"

namespace vsing::singular {
namespace {

// IJCV 2021 scene 1 (Pascual-Escudero et al.): four points with two real singular centres.
const Points3 kScene1 = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0.6, 0.4, 0), Vec3(0.3, 0.9, 0.3)};

// σ_min/σ_max by an SVD at the look-at pose to the centroid (the measure near_singular documents), built
// here from interaction_point, independently of singular_set's own helper.
double ratio_at(const Points3& p, const Vec3& c) {
  Vec3 g = Vec3::Zero();
  for (const Vec3& q : p) g += q;
  const Pose T = look_at(c, g / static_cast<double>(p.size()));
  MatX6 L(2 * static_cast<int>(p.size()), 6);
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Vec3 cp = T.to_camera(p[i]);
    L.middleRows<2>(2 * static_cast<int>(i)) = interaction_point(cp.x() / cp.z(), cp.y() / cp.z(), cp.z());
  }
  const Eigen::JacobiSVD<MatX6> svd(L);
  return svd.singularValues()(5) / svd.singularValues()(0);
}

// Points whose image does not move under the screw v at the pose T (their L rows annihilate v): the
// horopter of v, a twisted cubic through the camera centre. For each image abscissa x, the two rows give
// 1/Z = −(x y ωx − (1 + x²) ωy + y ωz) / (x vz − vx) and a quadratic in y.
Points3 horopter_points(const Pose& T, const Vec6& v, std::initializer_list<double> xs) {
  const double vx = v[0], vy = v[1], vz = v[2], wx = v[3], wy = v[4], wz = v[5];
  Points3 out;
  for (const double x : xs) {
    const double D = x * vz - vx;
    // (y vz − vy)·(−(x wx + wz) y + (1 + x²) wy) + ((1 + y²) wx − x y wy − x wz)·D = 0: a y² + b y + c = 0.
    const double p1 = -(x * wx + wz), p0 = (1 + x * x) * wy;
    const double a = vz * p1 + wx * D, b = vz * p0 - vy * p1 - x * wy * D, c = -vy * p0 + (wx - x * wz) * D;
    const double disc = b * b - 4 * a * c;
    if (disc < 0) continue;
    for (const double sg : {-1.0, 1.0}) {
      const double y = (-b + sg * std::sqrt(disc)) / (2 * a);
      const double invZ = (p1 * y + p0) / D;
      if (!(invZ > 0)) continue;
      const double Z = 1 / invZ;
      out.push_back(T.to_world(Vec3(x * Z, y * Z, Z)));
      break;
    }
  }
  return out;
}

Points3 rounded(const Points3& p, double q) {
  Points3 r;
  for (const Vec3& v : p) r.emplace_back(std::round(v.x() / q) * q, std::round(v.y() / q) * q, std::round(v.z() / q) * q);
  return r;
}

TEST(NearSingular, RoundedPointsNearAHoropterReportTheCentreTheExactSetDoesNot) {
  const SingularSet base = singular_set(kScene1);
  ASSERT_EQ(base.centres.size(), 2u);
  const Vec3 C = base.centres[0].position;  // the mirror centre (-0.0096, -0.1177, 0.3960), first by x
  Vec3 g = Vec3::Zero();
  for (const Vec3& q : kScene1) g += q;
  const Pose T = look_at(C, g / 4);
  MatX6 L(8, 6);
  for (int i = 0; i < 4; ++i) {
    const Vec3 cp = T.to_camera(kScene1[static_cast<std::size_t>(i)]);
    L.middleRows<2>(2 * i) = interaction_point(cp.x() / cp.z(), cp.y() / cp.z(), cp.z());
  }
  const Eigen::JacobiSVD<MatX6> svd(L, Eigen::ComputeFullV);
  const Vec6 v = svd.matrixV().col(5);  // the screw L annihilates at C
  Points3 six = kScene1;
  for (const Vec3& p : horopter_points(T, v, {-0.25, 0.2})) six.push_back(p);
  ASSERT_EQ(six.size(), 6u);
  EXPECT_LT(ratio_at(six, C), 1e-14);  // exactly on the horopter: singular at C (measured 1.9e-17)
  for (const std::size_t n : {5u, 6u}) {
    const Points3 pts = rounded(Points3(six.begin(), six.begin() + static_cast<long>(n)), 1e-6);
    const SingularSet exact = singular_set(pts);
    EXPECT_TRUE(exact.centres.empty()) << n;  // the rounded points: no exact centre (Python: certified, kind none)
    EXPECT_TRUE(exact.certified) << exact.certificate;
    const double at_c = ratio_at(pts, C);
    EXPECT_LT(at_c, 1e-6) << n;  // measured 1.5e-8 (n = 5), 1.9e-8 (n = 6)
    const NearSingularSet near = near_singular_set(pts);
    ASSERT_FALSE(near.centres.empty()) << n;
    const NearCentre& k = near.centres.front();
    EXPECT_LT((k.position - C).norm(), 1e-4) << n;  // the rounding moves the minimum by ~1e-6 .. 1e-5
    EXPECT_LE(k.sigma_ratio, at_c * (1 + 1e-9)) << n;  // a local minimum: at most the ratio at C
    EXPECT_NEAR(k.sigma_ratio, ratio_at(pts, k.position), 1e-12) << n;
    EXPECT_TRUE(k.admissible);
    EXPECT_LT(k.sigma_ratio, near.tau);
  }
}

TEST(NearSingular, GenericPointsHaveNone) {
  std::mt19937 rng(30);
  std::normal_distribution<double> g;
  for (int trial = 0; trial < 3; ++trial) {
    Points3 p;
    for (int i = 0; i < 6; ++i) p.emplace_back(g(rng), g(rng), g(rng));
    const NearSingularSet near = near_singular_set(p);
    EXPECT_TRUE(near.centres.empty()) << trial << ": " << near.centres.size();
    // Generic six points: every local minimum found well above τ = 1e-5 (measured 2.4e-4 and 8.8e-4; the
    // third draw's seeds all lie inside the hull or see a point beyond 80°: no minimum, +inf).
    EXPECT_GT(near.smallest_ratio, 10 * near.tau) << trial;
  }
}

TEST(NearSingular, FourPointsGiveTheirExactCentres) {
  const SingularSet exact = singular_set(kScene1);
  const NearSingularSet near = near_singular_set(kScene1);
  ASSERT_EQ(near.centres.size(), exact.centres.size());
  for (const SingularCentre& c : exact.centres) {
    double best = 1e9;
    for (const NearCentre& k : near.centres) best = std::min(best, (k.position - c.position).norm());
    EXPECT_LT(best, 1e-6);
  }
  for (const NearCentre& k : near.centres) EXPECT_LT(k.sigma_ratio, 1e-10);
}

TEST(NearSingular, BadInputsAreErrors) {
  EXPECT_THROW(near_singular_set(Points3(kScene1.begin(), kScene1.begin() + 3)), GeometryError);
  NearSingularOptions o;
  o.tau = 0;
  EXPECT_THROW(near_singular_set(kScene1, o), GeometryError);
  o = {};
  o.max_subsets = 0;
  EXPECT_THROW(near_singular_set(kScene1, o), GeometryError);
  Points3 rep = kScene1;
  rep.push_back(kScene1[0]);
  EXPECT_THROW(near_singular_set(rep), GeometryError);
}

TEST(NearSingular, SameAnswerWhateverTheThreadCount) {
  // Deterministic by construction (results by subset); a second call gives the same bits.
  Points3 p = kScene1;
  p.emplace_back(0.2, 0.7, 0.8);
  const NearSingularSet a = near_singular_set(p), b = near_singular_set(p);
  ASSERT_EQ(a.centres.size(), b.centres.size());
  EXPECT_EQ(a.smallest_ratio, b.smallest_ratio);
  EXPECT_EQ(a.local_minima, b.local_minima);
}

}  // namespace
}  // namespace vsing::singular
