// Tests of vsing/singular/singular_set: the exact singular set of n points against a hand-derived case,
// two published IJCV 2021 scenes, an independent sympy Gröbner computation, a dense grid of σ_min/σ_max,
// permutations of the points, and the degenerate inputs it must name.
#include "vsing/singular/singular_set.h"

#include <gtest/gtest.h>

#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <random>
#include <sstream>

#include "vsing/core/interaction.h"
#include "vsing/core/pose.h"
#include "vsing/reconstruct/isolated.h"
#include "support/test_paths.h"


namespace vsing::singular {
using reconstruct::find_isolated_singularities;
using reconstruct::IsolatedReport;
using reconstruct::SingularCandidate;
using reconstruct::sigma_ratio;
using reconstruct::SweepBox;
namespace {

Points3 ijcv_scene(double d1, double d2, double d3, double d4, double d5) {
  // src/scene.cpp of github.com/oKermorgant/singularity_4points: (0,0,0), (1,0,0), (d1,d2,0), (d3,d4,d5).
  return {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(d1, d2, 0), Vec3(d3, d4, d5)};
}

double nearest(const SingularSet& s, const Vec3& p) {
  double d = std::numeric_limits<double>::infinity();
  for (const SingularCentre& c : s.centres) d = std::min(d, (c.position - p).norm());
  return d;
}

// σ_min of the stacked L at an arbitrary orientation (independent of the library's look-at choice).
double sigma_min_at(const Points3& pts, const Pose& w_T_c) {
  MatX6 L(2 * static_cast<Eigen::Index>(pts.size()), 6);
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const Vec3 c_p = w_T_c.to_camera(pts[i]);
    L.middleRows<2>(2 * static_cast<Eigen::Index>(i)) = interaction_point(c_p.x() / c_p.z(), c_p.y() / c_p.z(), c_p.z());
  }
  return Eigen::JacobiSVD<MatX6>(L).singularValues()[5];
}

void expect_pairs_symmetric(const SingularSet& s) {
  for (std::size_t i = 0; i < s.centres.size(); ++i) {
    const SingularCentre& c = s.centres[i];
    ASSERT_GE(c.pair, 0);
    const SingularCentre& m = s.centres[static_cast<std::size_t>(c.pair)];
    EXPECT_EQ(m.pair, static_cast<int>(i));
    // C + C' = 2O to rounding: both come from ±y of one exact root, each rounded to double.
    EXPECT_LE((c.position + m.position - 2 * s.sphere_centre).norm(), 1e-12 * (1 + s.sphere_centre.norm()));
    EXPECT_LE((c.mirror - m.position).norm(), 1e-12 * (1 + s.sphere_centre.norm()));
  }
}

TEST(SingularSet, RegularTetrahedronHasSixCentresOnTheAxes) {
  // Hand derivation: vertices v_k = (1,1,1), (1,−1,−1), (−1,1,−1), (−1,−1,1), O = 0, R² = 3; face k has unit
  // normal ∓v_k/√3 at distance h = 1/√3. On every cylinder |x|² − (u_k·x)² = R² − h², so (v_k·x)²/3 = 1/3 + λ
  // and |x|² = 3 + λ for one λ: all |v_k·x| = w, and Σ v_k = 0 forces signs (+,+,−,−), i.e. x = (w, 0, 0)
  // up to permutation; then w² = 3 + λ = 1 + 3λ gives λ = 1, w = ±2 (w = 0 would need λ = −3 and w² = −8).
  // So exactly six centres, (±2,0,0), (0,±2,0), (0,0,±2), all outside the tetrahedron (admissible).
  const Points3 p = {Vec3(1, 1, 1), Vec3(1, -1, -1), Vec3(-1, 1, -1), Vec3(-1, -1, 1)};
  const SingularSet s = singular_set(p);
  EXPECT_STREQ(s.kind(), "points");
  EXPECT_TRUE(s.certified) << s.certificate;
  EXPECT_EQ(s.eliminant_degree, 3);
  EXPECT_EQ(s.real_pairs, 3);
  ASSERT_EQ(s.centres.size(), 6u);
  // The value's geometry is its centres: distance() is the distance to the nearest, 0 at each (by hand:
  // from the origin every centre is 2 away).
  ASSERT_EQ(s.locus.centres.size(), 6u);
  for (const SingularCentre& c : s.centres) EXPECT_NEAR(s.distance(c.position), 0.0, 1e-12);
  EXPECT_NEAR(s.distance(Vec3::Zero()), 2.0, 1e-12);
  EXPECT_NEAR(s.closest_approach(Vec3(-5, 0, 0), Vec3(5, 0, 0)).distance, 0.0, 1e-12);
  EXPECT_LE(s.sphere_centre.norm(), 1e-15);
  for (int a = 0; a < 3; ++a)
    for (double sg : {-2.0, 2.0}) {
      Vec3 e = Vec3::Zero();
      e[a] = sg;
      EXPECT_LE(nearest(s, e), 1e-13) << e.transpose();  // a few ulps of |x| = 2
    }
  for (const SingularCentre& c : s.centres) {
    EXPECT_TRUE(c.admissible);
    EXPECT_TRUE(c.certified);
    EXPECT_LE(c.sigma_min, 1e-10);
  }
  expect_pairs_symmetric(s);
}

TEST(SingularSet, PublishedIjcvScenesOneAndTwo) {
  // Pascual-Escudero et al., IJCV 2021, config.yaml of github.com/oKermorgant/singularity_4points
  // (data/singular_set/ijcv_published.csv): scene 1 (d = 0.6 0.4 0.3 0.9 0.3) and scene 2 (0.7 0.3 0.3 0.8 0.3),
  // one singular centre each, printed with 10 significant digits (hence 1e-8). The full sets (two centres
  // each) come from the independent sympy Gröbner computation data/singular_set/reference_groebner.py
  // (ijcv_reference_centres.csv, 17 digits, compared to 1e-12: both are double-accurate roots).
  struct Scene {
    Points3 p;
    Vec3 published;
    std::vector<Vec3> reference;
  };
  const std::vector<Scene> scenes = {
      {ijcv_scene(0.6, 0.4, 0.3, 0.9, 0.3), Vec3(1.009595331, -0.08231952894, 2.504038525),
       {Vec3(-0.0095953305742528926, -0.11768047106040759, 0.39596147452765873),
        Vec3(1.0095953305742529, -0.082319528939592365, 2.5040385254723412)}},
      {ijcv_scene(0.7, 0.3, 0.3, 0.8, 0.3), Vec3(1.019461993, -0.3419832309, 2.546854000),
       {Vec3(-0.019461992972724641, -0.05801676909999201, 0.25314599950709793),
        Vec3(1.0194619929727247, -0.34198323090000809, 2.5468540004929028)}}};
  for (const Scene& sc : scenes) {
    const SingularSet s = singular_set(sc.p);
    EXPECT_TRUE(s.certified) << s.certificate;
    ASSERT_EQ(s.centres.size(), sc.reference.size());
    EXPECT_LE(nearest(s, sc.published), 1e-8);
    for (const Vec3& r : sc.reference) EXPECT_LE(nearest(s, r), 1e-12);
    for (const SingularCentre& c : s.centres) EXPECT_LE(c.sigma_min, 1e-10);
    expect_pairs_symmetric(s);
  }
}

TEST(SingularSet, RandomObjectsSingularCentresAndSymmetry) {
  // 60 random tetrahedra (fixed seed): each count is even and 2..6 (the IJCV bound), every centre singular
  // (σ_min ≤ 1e-10: an exact root gives σ_min ~ ε·‖L‖), on every cylinder to 1e-12 relative, pairs symmetric.
  std::mt19937_64 rng(20240601);
  std::uniform_real_distribution<double> U(-1, 1);
  std::map<std::size_t, int> hist;
  for (int trial = 0; trial < 60; ++trial) {
    Points3 p;
    for (int i = 0; i < 4; ++i) p.emplace_back(U(rng), U(rng), U(rng));
    const SingularSet s = singular_set(p);
    ASSERT_TRUE(s.certified) << s.certificate;
    ++hist[s.centres.size()];
    EXPECT_GE(s.centres.size(), 2u);
    EXPECT_LE(s.centres.size(), 6u);
    EXPECT_EQ(s.centres.size() % 2, 0u);
    EXPECT_EQ(2 * s.real_pairs, static_cast<int>(s.centres.size()));
    EXPECT_EQ(s.real_pairs + s.complex_pairs, 3);
    const double scale = 1 + s.sphere_centre.norm();
    for (const SingularCentre& c : s.centres) {
      if (c.coincides_with_point < 0 && std::isfinite(c.sigma_min)) {
        EXPECT_LE(c.sigma_min, 1e-10) << trial;
        EXPECT_LE(c.sigma_ratio, 1e-14) << trial;  // scale-free: ε·cond of the root ≈ 1e-16 here
      }
      EXPECT_LE(c.residual, 1e-12 * scale) << trial;
    }
    expect_pairs_symmetric(s);
  }
  EXPECT_GE(hist[2] + hist[4] + hist[6], 60);
}

TEST(SingularSet, RankDropDoesNotDependOnTheOrientation) {
  // At a returned centre σ_min(L) ≈ 0 for any orientation that keeps every depth away from 0; one step of
  // 1e-3 away from it σ_min is many orders larger (an isolated singular point).
  const Points3 p = ijcv_scene(0.6, 0.4, 0.3, 0.9, 0.3);
  const SingularSet s = singular_set(p);
  ASSERT_FALSE(s.centres.empty());
  const Vec3 C = s.centres.back().position;  // the published one, at z ≈ 2.5 above the points
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> U(-0.3, 0.3);
  for (int k = 0; k < 10; ++k) {
    const Vec3 target = Vec3(0.5, 0.3, 0.1) + Vec3(U(rng), U(rng), 0.0);
    const Pose w_T_c = look_at(C, target, U(rng) * 10);
    EXPECT_LE(sigma_min_at(p, w_T_c), 1e-10);
    const Pose off = look_at(C + Vec3(1e-3, 0, 0), target, 0.0);
    EXPECT_GE(sigma_min_at(p, off), 1e-6);
  }
}

TEST(SingularSet, NoMissedCentreOnADenseGrid) {
  // An independent search: local minima of σ_min/σ_max on a 49³ grid of camera centres, refined by BOBYQA
  // (find_isolated_singularities). Every singular grid minimum must be a returned centre, and every returned
  // centre in the box with every point well in front must be found by the grid.
  for (const Points3& p : {ijcv_scene(0.6, 0.4, 0.3, 0.9, 0.3), ijcv_scene(0.5, 0.3, 0.9, 0.9, 0.3)}) {
    const SingularSet s = singular_set(p);
    SweepBox box;
    box.origin = Vec3(-1.5, -1.5, -1.5);
    box.n = Eigen::Vector3i::Constant(49);
    box.step = Vec3::Constant(5.0 / 48);  // 37³ (step 0.14) leaves the centre next to the points 0.19 away
    const IsolatedReport rep = find_isolated_singularities(p, box, 1e-7, 40);
    int matched = 0;
    for (const SingularCandidate& m : rep.minima) {
      if (!m.singular) continue;
      EXPECT_LE(nearest(s, m.position), 1e-4) << m.position.transpose();  // BOBYQA's tolerance on a kink
      ++matched;
    }
    for (const SingularCentre& c : s.centres) {
      if (!box.contains(c.position) || !std::isfinite(sigma_ratio(p, c.position))) continue;
      double d = std::numeric_limits<double>::infinity();
      for (const SingularCandidate& m : rep.minima) d = std::min(d, (m.position - c.position).norm());
      EXPECT_LE(d, box.step[0]) << c.position.transpose();  // the grid found it within one cell
    }
    EXPECT_GE(matched, 1);
  }
}

TEST(SingularSet, SameAnswerWhateverThePointOrder) {
  // All 24 orders of scene 1: the same set to 1e-12 (the exact roots are the same; only rounding differs).
  Points3 p = ijcv_scene(0.6, 0.4, 0.3, 0.9, 0.3);
  const SingularSet ref = singular_set(p);
  std::vector<int> idx = {0, 1, 2, 3};
  int perms = 0;
  do {
    Points3 q;
    for (int i : idx) q.push_back(p[static_cast<std::size_t>(i)]);
    const SingularSet s = singular_set(q);
    ASSERT_EQ(s.centres.size(), ref.centres.size());
    for (std::size_t k = 0; k < s.centres.size(); ++k)
      EXPECT_LE((s.centres[k].position - ref.centres[k].position).norm(), 1e-12);
    ++perms;
  } while (std::next_permutation(idx.begin(), idx.end()));
  EXPECT_EQ(perms, 24);
}

TEST(SingularSet, ThreePointsReturnTheCylinder) {
  const Points3 p = {Vec3(0.1, 0, 0), Vec3(-0.05, 0.08, 0), Vec3(-0.07, -0.06, 0)};
  const SingularSet s = singular_set(p);
  EXPECT_STREQ(s.kind(), "cylinder");
  ASSERT_EQ(s.locus.kind, SingularLocus::Kind::Cylinder);
  const Cylinder c = singularity_cylinder(p);  // the closed form
  EXPECT_NEAR(s.locus.cylinder.radius, c.radius, 1e-15);
  EXPECT_TRUE(s.centres.empty());
  // distance() is the signed cylinder distance: −r on the axis, 0 at an object point.
  EXPECT_NEAR(s.distance(c.center + 0.3 * c.axis), -c.radius, 1e-15);
  EXPECT_NEAR(s.distance(p[1]), 0.0, 1e-15);
}

TEST(SingularSet, CoplanarNonConcyclicHasNoCentre) {
  // Four coplanar, non-concyclic points: circles 123 and 124 meet only at points 1 and 2, neither on circle 134
  // resp. 234, so the cylinders (all normal to the plane) share no point: empty and certified exactly.
  const Points3 p = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(1, 1.2, 0), Vec3(0, 1, 0)};
  const SingularSet s = singular_set(p);
  EXPECT_STREQ(s.kind(), "none");
  EXPECT_EQ(s.degeneracy, "coplanar");
  EXPECT_TRUE(s.certified);
  EXPECT_TRUE(s.centres.empty());
  // Independent check on two of the cylinders: at a point of the axis-parallel line over point 1 (on circles
  // 123, 124, 134), the cylinder of 2, 3, 4 is missed by a finite distance.
  const Cylinder c234 = singularity_cylinder(Points3{p[1], p[2], p[3]});
  EXPECT_GT(std::abs(c234.signed_distance(Vec3(0, 0, 0.7))), 1e-3);
}

TEST(SingularSet, SquareCylindersCoincideButLKeepsFullRank) {
  // A unit square: all four triples have the same circumcircle, so the same cylinder; the stacked 8 × 6 L
  // keeps full rank on it (the triples' kernels differ). Checked here independently at a few centres of
  // that cylinder off the plane (σ_min of an SVD at a look-at pose), and reported as not certified.
  const Points3 p = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(1, 1, 0), Vec3(0, 1, 0)};
  const SingularSet s = singular_set(p);
  EXPECT_STREQ(s.kind(), "none");
  EXPECT_EQ(s.degeneracy, "concyclic");
  EXPECT_FALSE(s.certified);
  EXPECT_NE(s.certificate.find("concyclic"), std::string::npos);
  EXPECT_TRUE(s.centres.empty());
  const double r = std::sqrt(0.5);
  for (double th : {0.3, 1.4, 2.9}) {
    const Vec3 C(0.5 + r * std::cos(th), 0.5 + r * std::sin(th), 1.0);
    EXPECT_GT(sigma_min_at(p, look_at(C, Vec3(0.5, 0.5, 0))), 1e-3);
    // while each triple's 6 × 6 block is singular there (C is on their common cylinder)
    const Points3 t = {p[0], p[1], p[2]};
    EXPECT_LE(sigma_min_at(t, look_at(C, Vec3(0.5, 0.5, 0))), 1e-12);
  }
}

TEST(SingularSet, FivePointsInGeneralPositionHaveNoCentre) {
  // Generic fifth points: the base four's pairs are all excluded by the other cylinders (exact sign tests),
  // and an independent dense grid finds no singular minimum either.
  std::mt19937_64 rng(99);
  std::uniform_real_distribution<double> U(-1, 1);
  for (int trial = 0; trial < 5; ++trial) {
    Points3 p = ijcv_scene(0.6, 0.4, 0.3, 0.9, 0.3);
    p.emplace_back(U(rng), U(rng), U(rng));
    const SingularSet s = singular_set(p);
    EXPECT_TRUE(s.certified) << s.certificate;
    EXPECT_TRUE(s.centres.empty()) << s.certificate;
    EXPECT_NE(s.certificate.find("excluded"), std::string::npos);
  }
  Points3 p = ijcv_scene(0.6, 0.4, 0.3, 0.9, 0.3);
  p.emplace_back(0.2, 0.1, 0.7);
  SweepBox box;
  box.origin = Vec3(-1.5, -1.5, -1.5);
  box.n = Eigen::Vector3i::Constant(33);
  box.step = Vec3::Constant(5.0 / 32);
  const IsolatedReport rep = find_isolated_singularities(p, box, 1e-7, 20);
  EXPECT_EQ(rep.singular_count(), 0u);
}

TEST(SingularSet, DegenerateInputsAreNamed) {
  auto msg = [](const Points3& p) {
    try {
      (void)singular_set(p);
    } catch (const GeometryError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(msg({Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 1)}).find("points 2, 3 coincide"),
            std::string::npos);
  EXPECT_NE(msg({Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(2, 0, 0), Vec3(0, 1, 1)}).find("points 1, 2, 3 are collinear"),
            std::string::npos);
  EXPECT_NE(msg({Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(2, 1e-12, 0), Vec3(0, 1, 1)}).find("collinear"),
            std::string::npos);
  EXPECT_NE(msg({Vec3(0, 0, 0), Vec3(1, 0, 0)}).find("at least three"), std::string::npos);
  // Near-coplanar (6·volume / edge³ = 3e-11 < 1e-9): computed exactly, but named.
  const SingularSet s = singular_set(ijcv_scene(0.6, 0.4, 0.3, 0.9, 3e-11));
  EXPECT_EQ(s.degeneracy, "near-coplanar");
  ASSERT_FALSE(s.warnings.empty());
}

// Distance from x to every triple cylinder, in long double from the points alone (independent of the library's
// exact code): the largest one. A centre is on every cylinder, so this is at most its distance to the exact centre.
long double farthest_cylinder(const Points3& p, const Vec3& x) {
  using V = Eigen::Matrix<long double, 3, 1>;
  long double worst = 0;
  for (std::size_t i = 0; i < p.size(); ++i)
    for (std::size_t j = i + 1; j < p.size(); ++j)
      for (std::size_t k = j + 1; k < p.size(); ++k) {
        const V a = p[i].cast<long double>(), u = p[j].cast<long double>() - a, v = p[k].cast<long double>() - a;
        const V w = u.cross(v);
        const V cc = a + (u.squaredNorm() * v.cross(w) + v.squaredNorm() * w.cross(u)) / (2 * w.squaredNorm());
        const V d = x.cast<long double>() - cc;
        const long double rho = (d - w * (w.dot(d) / w.squaredNorm())).norm();
        worst = std::max(worst, std::abs(rho - (a - cc).norm()));
      }
  return worst;
}

TEST(SingularSet, NearCollinearTripleCentresAreWhereTheCertificateSays) {
  // Red-team case (issue 33): a triple 2.5e-8 from collinear has a cylinder of radius ~1e7; the old long-double
  // back-substitution put both centres ~120 m off and still said "certified". Reference: sympy Gröbner basis at
  // 30 digits, data/singular_set/reference_groebner.py --points near_collinear_points.csv near_collinear.
  const Points3 p{Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(2, 0, 1e-7), Vec3(0.3, 0.9, 0.3)};
  const SingularSet s = singular_set(p);
  ASSERT_TRUE(s.certified) << s.certificate;
  ASSERT_EQ(s.centres.size(), 2u);
  const Vec3 ref0(0.3000000314500007, 1.0000000148333328, -1.0500000628999905e-08);
  const Vec3 ref1(0.69999996854999935, -6666666.9000000479, 20000000.000000112);
  EXPECT_LE(nearest(s, ref0), 1e-12);
  EXPECT_LE(nearest(s, ref1), 1e-7);  // 17 digits of a coordinate of 2e7
  for (const SingularCentre& c : s.centres) {
    EXPECT_TRUE(c.certified);
    // position_tol × (longest edge 2 + distance from the sphere centre) + the double rounding
    EXPECT_LE(c.error_bound, 1e-9 * (2 + (c.position - s.sphere_centre).norm()) + 4e-16 * c.position.norm());
    EXPECT_LE(c.residual, c.error_bound * (1 + 1e-9));
  }
}

TEST(SingularSet, EveryCertifiedCentreIsOnEveryCylinderForNearCollinearFamilies) {
  // The class, not the example: third point lifted by 1e-4 ... 1e-8 (above the 1e-9 collinearity refusal), a
  // fifth point on the sphere of the other cases left out: every certified centre must be within its proven
  // bound of every cylinder (checked independently in long double, slack 1e-10 x the cylinder radius scale).
  for (double h : {1e-4, 1e-5, 1e-6, 1e-7, 3e-8}) {
    for (const Vec3& q : {Vec3(0.3, 0.9, 0.3), Vec3(-0.4, 0.7, 0.5), Vec3(1.7, -0.6, 0.2)}) {
      const Points3 p{Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(2, 0, h), q};
      const SingularSet s = singular_set(p);
      for (const SingularCentre& c : s.centres) {
        const long double far = farthest_cylinder(p, c.position);
        // long double rounding of a cylinder of radius R = 1/h (no cancellation in w): ~1e-19 R, times 100
        const long double slack = 1e-17L / h;
        if (c.certified) {
          EXPECT_LE(far, c.error_bound + slack) << h << " " << c.position.transpose();
        }
        EXPECT_LE(c.residual, c.error_bound * (1 + 1e-9) + 1e-300) << h;
      }
      EXPECT_EQ(s.certified, std::all_of(s.centres.begin(), s.centres.end(), [](const SingularCentre& c) {
        return c.certified;
      })) << s.certificate;
    }
  }
}

TEST(SingularSet, APositionNotProvedIsNotCertifiedAndSaysWhy) {
  // A root box refined to 8 bits only (what an ill-conditioned centre gets when 4096 are not enough) proves the
  // position only to ~1e-3: the centres exist (the count is exact) but are labelled not certified, with their
  // bound, and the set's certificate says which check failed.
  SingularSetOptions o;
  o.max_root_bits = 8;
  const SingularSet s = singular_set(ijcv_scene(0.6, 0.4, 0.3, 0.9, 0.3), o);
  ASSERT_EQ(s.centres.size(), 2u);
  EXPECT_FALSE(s.certified);
  EXPECT_EQ(s.certificate.rfind("not certified: 2 centre(s) failed the position check", 0), 0u) << s.certificate;
  EXPECT_NE(s.certificate.find("the count itself is exact"), std::string::npos) << s.certificate;
  for (const SingularCentre& c : s.centres) {
    EXPECT_FALSE(c.certified);
    EXPECT_GT(c.error_bound, 1e-6);
    EXPECT_LT(c.error_bound, 1.0);
  }
  // Published centre (config.yaml scene 1) still within the (now loose) proven bound.
  const Vec3 pub(1.009595331, -0.08231952894, 2.504038525);
  const auto it = std::min_element(s.centres.begin(), s.centres.end(), [&](const auto& a, const auto& b) {
    return (a.position - pub).norm() < (b.position - pub).norm();
  });
  EXPECT_LE((it->position - pub).norm(), it->error_bound + 1e-9);
  // The default refines further and certifies the same scene.
  EXPECT_TRUE(singular_set(ijcv_scene(0.6, 0.4, 0.3, 0.9, 0.3)).certified);
}

TEST(SingularSet, ReferenceFileMatchesTheTestValues) {
  // The reference CSV in data/ is what the test above hard-codes (so the provenance stays checkable).
  std::ifstream in(std::string(VSING_TEST_DATA_DIR) + "/singular_set/ijcv_reference_centres.csv");
  ASSERT_TRUE(in.good());
  std::string line;
  std::getline(in, line);
  int rows = 0;
  const Points3 s1 = ijcv_scene(0.6, 0.4, 0.3, 0.9, 0.3), s2 = ijcv_scene(0.7, 0.3, 0.3, 0.8, 0.3);
  const SingularSet a = singular_set(s1), b = singular_set(s2);
  while (std::getline(in, line)) {
    std::stringstream ss(line);
    std::string f[5];
    for (auto& x : f) std::getline(ss, x, ',');
    const Vec3 r(std::stod(f[2]), std::stod(f[3]), std::stod(f[4]));
    EXPECT_LE(nearest(f[0] == "1" ? a : b, r), 1e-12);
    ++rows;
  }
  EXPECT_EQ(rows, 4);
}

}  // namespace
}  // namespace vsing::singular
