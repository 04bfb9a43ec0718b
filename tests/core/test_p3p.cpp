// Tests of vsing/core/p3p: every P3P solution reproduces the image and the true pose is among them; the fast
// and certified paths agree; an independent brute-force solve (a dense scan of the first depth along the four
// branches of the distance equations, bisection in long double — no quartic) finds the same positive
// solutions; the danger cylinder's double root (Zhang & Hu 2006; Sun, Li & Li, arXiv 2602.12525); 2 or 4
// positive solutions far from the points (Wang, Hu & Zhang, IVC 2020, arXiv 1901.11464); degenerate and bad
// inputs.
#include "vsing/core/p3p.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "support/random_scene.h"

using namespace vsing;

namespace {

double pose_distance(const Pose& a, const Pose& b) { return (a.w_c - b.w_c).norm() + (a.w_R_c - b.w_R_c).norm(); }

// Independent of vsing's quartic: unit bearings, depth d1 of the first point scanned on (0, d_max] (uniform in
// √(d_max − d1)), d2 = d1 c12 ± √(D12² − d1² s12²) and d3 likewise, sign changes of |d2 b2 − d3 b3|² − D23²
// bisected in long double. Returns the positive solutions' depths along the unit bearings.
std::vector<std::array<long double, 3>> brute_force_positive(const Points3& w, const VecX& xy, int samples) {
  using LD = long double;
  std::array<LD, 3> b[3];
  for (int i = 0; i < 3; ++i) {
    const LD x = xy[2 * i], y = xy[2 * i + 1], n = std::sqrt(x * x + y * y + 1);
    b[i] = {x / n, y / n, 1 / n};
  }
  auto dot = [](const std::array<LD, 3>& a, const std::array<LD, 3>& c) { return a[0] * c[0] + a[1] * c[1] + a[2] * c[2]; };
  auto dist = [&](int i, int j) {
    LD s = 0;
    for (int k = 0; k < 3; ++k) {
      const LD d = static_cast<LD>(w[static_cast<std::size_t>(i)][k]) - static_cast<LD>(w[static_cast<std::size_t>(j)][k]);
      s += d * d;
    }
    return std::sqrt(s);
  };
  const LD D12 = dist(0, 1), D13 = dist(0, 2), D23 = dist(1, 2);
  const LD c12 = dot(b[0], b[1]), c13 = dot(b[0], b[2]);
  const LD dmax = std::min(D12 / std::sqrt(1 - c12 * c12), D13 / std::sqrt(1 - c13 * c13));
  auto eval = [&](LD d1, int s2, int s3, LD& r, std::array<LD, 3>* d) {
    LD q2 = D12 * D12 - d1 * d1 * (1 - c12 * c12), q3 = D13 * D13 - d1 * d1 * (1 - c13 * c13);
    q2 = std::max<LD>(q2, 0);
    q3 = std::max<LD>(q3, 0);
    const LD d2 = d1 * c12 + (s2 ? 1 : -1) * std::sqrt(q2), d3 = d1 * c13 + (s3 ? 1 : -1) * std::sqrt(q3);
    if (d2 <= 0 || d3 <= 0) return false;
    LD e = 0;
    for (int k = 0; k < 3; ++k) e += (d2 * b[1][k] - d3 * b[2][k]) * (d2 * b[1][k] - d3 * b[2][k]);
    r = e - D23 * D23;
    if (d) *d = {d1, d2, d3};
    return true;
  };
  std::vector<std::array<LD, 3>> out;
  for (int s2 = 0; s2 < 2; ++s2)
    for (int s3 = 0; s3 < 2; ++s3) {
      LD prev_d = 0, prev_r = 0;
      bool prev_ok = false;
      for (int k = 1; k <= samples; ++k) {
        const LD t = 1 - static_cast<LD>(k) / samples, d1 = dmax * (1 - t * t);
        LD r = 0;
        const bool ok = eval(d1, s2, s3, r, nullptr);
        if (ok && prev_ok && (r <= 0) != (prev_r <= 0)) {
          LD lo = prev_d, hi = d1, rlo = prev_r;
          for (int it = 0; it < 200; ++it) {
            const LD mid = (lo + hi) / 2;
            LD rm;
            if (!eval(mid, s2, s3, rm, nullptr)) break;
            if ((rm <= 0) == (rlo <= 0)) {
              lo = mid;
              rlo = rm;
            } else {
              hi = mid;
            }
          }
          std::array<LD, 3> d;
          LD rr;
          if (eval((lo + hi) / 2, s2, s3, rr, &d)) out.push_back(d);
        }
        prev_ok = ok;
        prev_d = d1;
        prev_r = r;
      }
    }
  return out;
}

// Smallest relative gap between the v of two solutions (the brute force cannot separate closer roots).
double min_gap(const P3PResult& r) {
  double g = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i + 1 < r.solutions.size(); ++i)
    g = std::min(g, std::abs(r.solutions[i + 1].ratio - r.solutions[i].ratio) /
                        (1 + std::abs(r.solutions[i].ratio)));
  return g;
}

}  // namespace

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
      best = std::min(best, pose_distance(s, p));
    }
    EXPECT_LT(best, 1e-7) << "trial " << trial;
  }
}

TEST(P3P, FastAndCertifiedAgreeOnRandomPoses) {
  std::mt19937 rng(31);
  int checked = 0, counts[5] = {0, 0, 0, 0, 0};
  for (int trial = 0; trial < 400; ++trial) {
    const Points3 pts = test::random_triangle(rng);
    const Pose p = test::random_view(rng, pts, 4.0);
    const Features f = observe(p, pts);
    const P3PResult c = p3p_certified(pts, f.xy), q = p3p_fast(pts, f.xy);
    ASSERT_TRUE(c.certified);
    ASSERT_FALSE(c.degenerate);
    // A quartic has an even number of real roots counted with multiplicity.
    int with_mult = 0;
    for (const auto& s : c.solutions) with_mult += s.multiplicity;
    EXPECT_EQ(with_mult % 2, 0) << trial;
    double best = 1e9;
    for (const auto& s : c.solutions) {
      EXPECT_LT(s.residual, 1e-10) << trial;
      EXPECT_TRUE(s.v_lo <= s.ratio && s.ratio <= s.v_hi) << trial;
      if (s.positive) best = std::min(best, pose_distance(s.w_T_c, p));
    }
    EXPECT_LT(best, 1e-8) << "trial " << trial;  // the true pose is a positive solution
    ++counts[c.positive_count()];
    if (min_gap(c) < 1e-6) continue;  // near-double roots: the fast path may merge them (its contract)
    ++checked;
    ASSERT_EQ(q.real_count(), c.real_count()) << trial;
    EXPECT_EQ(q.positive_count(), c.positive_count()) << trial;
    for (std::size_t i = 0; i < c.solutions.size(); ++i) {
      EXPECT_NEAR(q.solutions[i].ratio, c.solutions[i].ratio, 1e-9 * (1 + std::abs(c.solutions[i].ratio))) << trial;
      EXPECT_LT(pose_distance(q.solutions[i].w_T_c, c.solutions[i].w_T_c), 1e-7) << trial;
      EXPECT_EQ(q.solutions[i].positive, c.solutions[i].positive) << trial;
    }
  }
  EXPECT_GT(checked, 350);
  EXPECT_EQ(counts[0], 0);  // the true pose is always there
}

TEST(P3P, NearTheDangerCylinderTheFastPathMissesNoSolution) {
  // Within 1e-5 … 1e-8 of the cylinder two roots nearly merge: where double and long double cannot tell them
  // apart the fast path defers to the exact one, so it returns exactly the certified positive set.
  std::mt19937 rng(12);
  std::uniform_real_distribution<double> u(0, 1);
  int deferred = 0;
  for (int trial = 0; trial < 200; ++trial) {
    const Points3 pts = test::random_triangle(rng);
    const double eps = std::pow(10.0, -5 - 3 * u(rng));
    const Vec3 c = test::centre_at_distance(pts, eps * singularity_cylinder(pts).radius,
                                            singularity_cylinder(pts).radius * (0.8 + 2 * u(rng)), 2 * M_PI * u(rng));
    const Vec3 centroid = (pts[0] + pts[1] + pts[2]) / 3.0;
    Features f;
    if (!try_observe(look_at(c, centroid, 2 * M_PI * u(rng)), pts, f, 0.1 * singularity_cylinder(pts).radius)) continue;
    const P3PResult ex = p3p_certified(pts, f.xy), q = p3p_fast(pts, f.xy);
    deferred += q.certified;
    ASSERT_EQ(q.positive_count(), ex.positive_count()) << trial;
    const double scale = (c - centroid).norm();
    for (const auto& s : ex.solutions) {
      if (!s.positive) continue;
      double best = 1e9;
      for (const auto& t : q.solutions)
        if (t.positive) best = std::min(best, (t.w_T_c.w_c - s.w_T_c.w_c).norm());
      EXPECT_LT(best, 1e-6 * scale) << trial;
    }
  }
  EXPECT_GT(deferred, 0);  // the filter is exercised
}

TEST(P3P, CertifiedPositiveSolutionsMatchAnIndependentBruteForce) {
  std::mt19937 rng(77);
  int compared = 0;
  for (int trial = 0; trial < 150; ++trial) {
    const Points3 pts = test::random_triangle(rng);
    const Pose p = test::random_view(rng, pts, 4.0);
    const Features f = observe(p, pts);
    const P3PResult c = p3p_certified(pts, f.xy);
    if (min_gap(c) < 1e-4) continue;  // closer roots than the scan resolves
    const auto bf = brute_force_positive(pts, f.xy, 20000);
    ++compared;
    ASSERT_EQ(static_cast<int>(bf.size()), c.positive_count()) << "trial " << trial;
    // Each brute-force solution is a certified one: depth along the unit bearing = λ_i |m_i|.
    for (const auto& d : bf) {
      double best = 1e9;
      for (const auto& s : c.solutions) {
        if (!s.positive) continue;
        double e = 0;
        for (int i = 0; i < 3; ++i)
          e = std::max(e, std::abs(static_cast<double>(d[static_cast<std::size_t>(i)]) -
                                   s.depths[i] * std::hypot(f.xy[2 * i], f.xy[2 * i + 1], 1.0)));
        best = std::min(best, e);
      }
      EXPECT_LT(best, 1e-9) << "trial " << trial;
    }
  }
  EXPECT_GT(compared, 130);
}

TEST(P3P, ACameraOnTheDangerCylinderIsADoubleRootReportedOnce) {
  // Camera at the origin, identity orientation; the points at depth h on the circle of centre (5, 0) and
  // radius 5 in the plane Z = h, which passes through the camera's foot (0, 0): the camera is exactly on the
  // circumcylinder (axis normal to the plane). Every coordinate and image coordinate is a double exactly.
  // On the danger cylinder two solutions merge into one of multiplicity 2 (Zhang & Hu 2006; Sun, Li & Li,
  // arXiv 2602.12525).
  const double h = 4;
  const Points3 cases[] = {
      {Vec3(8, 4, h), Vec3(2, 4, h), Vec3(9, -3, h)},
      {Vec3(9, 3, h), Vec3(1, -3, h), Vec3(10, 0, h)},
      {Vec3(2, -4, 2 * h), Vec3(8, 4, 2 * h), Vec3(5, 5, 2 * h)},
  };
  for (const Points3& pts : cases) {
    VecX xy(6);
    for (int i = 0; i < 3; ++i) {
      xy[2 * i] = pts[static_cast<std::size_t>(i)].x() / pts[static_cast<std::size_t>(i)].z();
      xy[2 * i + 1] = pts[static_cast<std::size_t>(i)].y() / pts[static_cast<std::size_t>(i)].z();
    }
    const Pose truth;  // identity
    const P3PResult c = p3p_certified(pts, xy);
    int near_truth = 0, double_at_truth = 0;
    for (const auto& s : c.solutions) {
      if (pose_distance(s.w_T_c, truth) < 1e-6) {
        ++near_truth;
        double_at_truth += s.multiplicity == 2 && s.positive;
      }
    }
    EXPECT_EQ(near_truth, 1);  // once, not twice
    EXPECT_EQ(double_at_truth, 1);
    // The fast path does not miss it either.
    const P3PResult q = p3p_fast(pts, xy);
    double best = 1e9;
    for (const auto& s : q.solutions) best = std::min(best, pose_distance(s.w_T_c, truth));
    EXPECT_LT(best, 1e-6);
    EXPECT_EQ(p3p_solutions(pts, xy).size(), static_cast<std::size_t>(c.positive_count()));
  }
}

TEST(P3P, FarFromThePointsThereAreTwoOrFourPositiveSolutions) {
  // Outside the three toroids the number of positive solutions is 2 or 4 (Wang, Hu & Zhang, IVC 2020, arXiv
  // 1901.11464); the toroids are bounded by the triangle's size, so cameras at 20–200 circumradii are outside.
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(0, 1);
  std::normal_distribution<double> g;
  int seen[5] = {0, 0, 0, 0, 0};
  for (int trial = 0; trial < 300; ++trial) {
    const Points3 pts = test::random_triangle(rng);
    const Cylinder cyl = singularity_cylinder(pts);
    Vec3 dir(g(rng), g(rng), g(rng));
    dir.normalize();
    if (std::abs(dir.dot(cyl.axis)) < 0.2) continue;  // not grazing the points' plane
    const Vec3 c = cyl.center + cyl.radius * (20 + 180 * u(rng)) * dir;
    const Pose p = look_at(c, cyl.center, 2 * M_PI * u(rng));
    const Features f = observe(p, pts);
    const P3PResult r = p3p_certified(pts, f.xy);
    const int n = r.positive_count();
    ++seen[n];
    EXPECT_TRUE(n == 2 || n == 4) << trial << ": " << n;
  }
  EXPECT_GT(seen[2] + seen[4], 200);
}

TEST(P3P, ACameraOnThePointsCircumcircleIsDegenerate) {
  // Points (3, 4), (0, 5), (−3, −4) on the circle of radius 5 in the plane z = 0, camera at (−5, 0, 0) on the
  // same circle looking along +x (camera x = world y, y = world z): by the inscribed angle theorem the camera
  // sees the same angles from anywhere on the arc, so the solutions are infinitely many. Images exact.
  const Points3 pts = {Vec3(3, 4, 0), Vec3(0, 5, 0), Vec3(-3, -4, 0)};
  VecX xy(6);
  xy << 0.5, 0, 1, 0, -2, 0;
  const P3PResult c = p3p_certified(pts, xy);
  EXPECT_TRUE(c.degenerate);
  EXPECT_TRUE(c.solutions.empty());
  EXPECT_TRUE(p3p_fast(pts, xy).degenerate);
  EXPECT_TRUE(p3p_solutions(pts, xy).empty());
  // The same camera off the circle (at (−6, 0, 0)) in the plane: collinear images, finitely many solutions,
  // the true pose among them.
  Mat3 R;
  R.col(0) = Vec3::UnitY();
  R.col(1) = Vec3::UnitZ();
  R.col(2) = Vec3::UnitX();
  const Pose truth(R, Vec3(-6, 0, 0));
  const Features f = observe(truth, pts);
  const P3PResult d = p3p_certified(pts, f.xy);
  EXPECT_FALSE(d.degenerate);
  double best = 1e9;
  for (const auto& s : d.solutions)
    if (s.positive) best = std::min(best, pose_distance(s.w_T_c, truth));
  EXPECT_LT(best, 1e-9);
}

TEST(P3P, BadInputsAreClearErrors) {
  const Points3 pts = {Vec3(0.1, 0, 1), Vec3(-0.05, 0.08, 1), Vec3(-0.07, -0.06, 1.02)};
  VecX xy(6);
  xy << 0.1, 0, -0.05, 0.08, -0.07, -0.06;
  auto message = [&](const Points3& w, const VecX& x) {
    try {
      p3p_certified(w, x);
    } catch (const GeometryError& e) {
      EXPECT_THROW(p3p_fast(w, x), GeometryError);
      return std::string(e.what());
    }
    return std::string("no error");
  };
  VecX bad = xy;
  bad[3] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_NE(message(pts, bad).find("image point 2 is not finite"), std::string::npos);
  bad = xy;
  bad[4] = std::numeric_limits<double>::infinity();
  EXPECT_NE(message(pts, bad).find("image point 3 is not finite"), std::string::npos);
  Points3 w = pts;
  w[1] = w[0];
  EXPECT_NE(message(w, xy).find("points 1 and 2 coincide"), std::string::npos);
  w = pts;
  w[2] = 2 * w[1] - w[0];
  EXPECT_NE(message(w, xy).find("collinear"), std::string::npos);
  w = pts;
  w[0].x() = std::numeric_limits<double>::quiet_NaN();
  EXPECT_NE(message(w, xy).find("point 1 is not finite"), std::string::npos);
  bad = xy;
  bad[4] = bad[0];
  bad[5] = bad[1];
  EXPECT_NE(message(pts, bad).find("image points 1 and 3 coincide"), std::string::npos);
  EXPECT_NE(message(pts, VecX(4)).find("expected 6 image coordinates"), std::string::npos);
  EXPECT_NE(message(Points3(pts.begin(), pts.begin() + 2), xy).find("expected 3 points"), std::string::npos);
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
