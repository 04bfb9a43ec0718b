// Per-sample fields: the same numbers as `vsing eval`'s evaluate_pose, the orientation-free identity
// det(L)(Z1Z2Z3)³ = (2A)²(r² − ρ²), the cone aggregates, and the circumcircle on a horizontal slice.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>

#include "map_test_util.h"
#include "vsing/map/sample.h"

namespace vsing::map {
namespace {

using test::map_scenario;
using test::maps_of;

int col(const MapSpec& m, const std::string& name) {
  const auto it = std::find(m.fields.begin(), m.fields.end(), name);
  return it == m.fields.end() ? -1 : static_cast<int>(it - m.fields.begin());
}

TEST(MapSample, MatchesEvaluatePoseAndTheDetIdentity) {
  const Scenario sc = map_scenario(
      "  maps:\n    - {name: h, type: horizontal, height: 0.4, extent: [-0.3, 0.3, -0.2, 0.2], resolution: [13, 9],"
      " orientation: {policy: look_at, target: [0.01, 0.02, 0.0], roll_deg: 30}}\n");
  const MapSpec m = maps_of(sc).at(0);
  const EvalContext ctx = make_eval_context(sc);
  SampleEvaluator ev(m, ctx, std::nullopt);
  std::vector<double> v(ev.field_count());
  const TriangleGeometry tg = triangle_geometry(sc.points[0], sc.points[1], sc.points[2]);
  for (std::uint64_t i = 0; i < m.grid.size(); ++i) {
    const Vec3 c = ev.evaluate(i, v.data());
    const Pose p = look_at(c, Vec3(0.01, 0.02, 0.0), 30 * M_PI / 180);
    const PoseEvaluation ref = evaluate_pose(p, ctx);
    ASSERT_TRUE(ref.valid);
    // Map samples and `vsing eval` share compute_metrics3; they differ only in how the pose is built (grid
    // position vs look_at here): equal to rounding (σ's to ε σ_max, det F to a few ε relative).
    // The map's names of σ_1 ... σ_6 (sigma_max, sigma_2 ... sigma_5, sigma_min: one name per quantity).
    const char* const names[] = {"sigma_max", "sigma_2", "sigma_3", "sigma_4", "sigma_5", "sigma_min"};
    for (int k = 0; k < 6; ++k) {
      ASSERT_GE(col(m, names[k]), 0) << names[k];
      EXPECT_NEAR(v[col(m, names[k])], ref.metrics.sigma[k], 1e-12 * ref.metrics.sigma[0]);
    }
    EXPECT_DOUBLE_EQ(v[col(m, "trace_F")], ref.metrics.trace_F);
    EXPECT_DOUBLE_EQ(v[col(m, "Z2")], ref.features.Z[1]);
    EXPECT_DOUBLE_EQ(v[col(m, "cyl_distance")], ref.cyl_distance);
    // Closed form of the domain notes: det(L)(Z1Z2Z3)³ = (2A)²(r² − ρ²), independent of the orientation.
    const double rhs = det_identity_rhs(sc.points, c);
    EXPECT_NEAR(v[col(m, "det_identity")], rhs, 1e-9 * (2 * tg.area) * (2 * tg.area) * tg.circumradius * tg.circumradius);
    // (nodes right above a point lie on the cylinder: there the sign is rounding noise)
    const double scale = (2 * tg.area) * (2 * tg.area) * tg.circumradius * tg.circumradius;
    if (std::abs(rhs) > 1e-9 * scale) {
      EXPECT_EQ(v[col(m, "sign_det_L")], rhs > 0 ? 1.0 : -1.0) << i;
      EXPECT_NEAR(v[col(m, "det_F")], ref.metrics.det_F, 1e-12 * ref.metrics.det_F) << i;
    }
    EXPECT_EQ(v[col(m, "valid")], 1.0);
    EXPECT_DOUBLE_EQ(v[col(m, "u")], c.x());
  }
}

// Blocks of samples (the sweep engine's path, through the batched metrics) give the same bytes as one
// sample at a time, for every orientation policy, a field of view, and four points (no batching), with
// block sizes that are not multiples of the batch width.
TEST(MapSample, BlocksEqualOneSampleAtATime) {
  const std::string cam = "camera: {fx: 800, fy: 800, u0: 320, v0: 240, width: 640, height: 480}\n";
  const std::string box = "type: box, extent: [-0.3, 0.3, -0.3, 0.3, 0.05, 0.6], resolution: [7, 6, 5]";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"    - {name: a, " + box + "}\n", ""},
      {"    - {name: b, " + box + ", fov: true, orientation: {policy: look_at, target: [0.02, 0.0, 0.0], roll_deg: 20}}\n", cam},
      {"    - {name: c, " + box + ", orientation: {policy: cone, count: 5, half_angle_deg: 25, seed: 3}}\n", ""},
      {"    - {name: d, " + box + ", orientation: {policy: fixed, quaternion: [0, 1, 0, 0]}}\n", ""},
      // Looking along +x (camera z = world x): from centres between the points some are behind the camera,
      // so blocks mix valid samples with samples that stop half-way through their points.
      {"    - {name: g, type: box, extent: [-0.12, 0.12, -0.1, 0.1, 0.05, 0.2], resolution: [13, 5, 4],"
       " orientation: {policy: fixed, quaternion: [0.5, 0.5, 0.5, 0.5]}}\n", ""},
      {"    - {name: e, type: vertical, extent: [-0.3, 0.3, 0.02, 0.5], resolution: [23, 19],"
       " fields: [sigma_min, cond, det_L, lambda_min_F, cyl_distance]}\n", ""},
  };
  auto same = [](double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; };
  for (int four = 0; four < 2; ++four)
    for (const auto& [yaml, extra] : cases) {
      if (four && yaml.find("vertical") != std::string::npos) continue;  // needs the three points' cylinder
      const std::string pts4 = four ? "points:\n  - [0.10, 0.00, 0.0]\n  - [-0.05, 0.08, 0.0]\n  - [-0.07, -0.06, 0.0]\n  - [0.0, 0.02, 0.05]\n" : "";
      const Scenario sc = four ? parse_scenario("name: t\n" + pts4 + extra + "sweep:\n  maps:\n" + yaml, "t.yaml")
                               : map_scenario("  maps:\n" + yaml, extra);
      const MapSpec m = maps_of(sc).at(0);
      const EvalContext ctx = make_eval_context(sc);
      SampleEvaluator ev(m, ctx, sc.camera);
      const std::size_t nf = ev.field_count(), n = m.grid.size();
      std::vector<double> one(nf), key1(3), rows(n * nf), keys(3 * n);
      std::vector<Vec3> centres(n);
      for (std::size_t first = 0, bs = 1; first < n; first += bs, bs = bs * 3 + 1) {
        const std::size_t count = std::min(bs, n - first);
        ev.evaluate(first, count, rows.data() + first * nf, centres.data() + first, keys.data() + 3 * first);
      }
      // And every pair of neighbours as a block of two (a valid sample followed by one that stops at a point
      // behind the camera leaves one lane for the one-matrix kernel).
      std::vector<double> pair_rows(2 * nf), pair_keys(6), single(nf);
      std::vector<Vec3> pair_centres(2);
      for (std::size_t first = 0; first + 1 < n; ++first) {
        ev.evaluate(first, 2, pair_rows.data(), pair_centres.data(), pair_keys.data());
        for (std::size_t j = 0; j < 2; ++j) {
          ev.evaluate(first + j, single.data());
          for (std::size_t f = 0; f < nf; ++f)
            ASSERT_TRUE(same(single[f], pair_rows[j * nf + f])) << m.name << " pair at " << first << " field " << m.fields[f];
        }
      }
      int singular = 0, valid = 0;
      for (std::size_t i = 0; i < n; ++i) {
        const Vec3 c = ev.evaluate(i, one.data(), key1.data());
        ASSERT_EQ(c, centres[i]);
        for (std::size_t f = 0; f < nf; ++f)
          ASSERT_TRUE(same(one[f], rows[i * nf + f])) << m.name << " sample " << i << " field " << m.fields[f] << ": " << one[f] << " vs " << rows[i * nf + f];
        for (int k = 0; k < 3; ++k) ASSERT_TRUE(same(key1[static_cast<std::size_t>(k)], keys[3 * i + static_cast<std::size_t>(k)]));
        singular += keys[3 * i + 1] != 0;
        valid += keys[3 * i] != 0;
      }
      // The vertical slice through the axis crosses the cylinder: singular samples are among the compared;
      // the +x views have samples with points behind the camera (valid 0) among valid ones.
      if (m.name == "e" && !four) {
        EXPECT_GT(singular, 0);
      }
      if (m.name == "g") {
        EXPECT_GT(valid, 0);
        EXPECT_LT(valid, static_cast<int>(n));
      }
    }
}

TEST(MapSample, HorizontalSliceMinimaLieOnTheCircumcircleAndTheSignFlipsAcrossIt) {
  // 201 × 201 at z = 0.5, offset by 0.37 spacing so that no node falls exactly on the circle.
  const double d = 0.4 / 200, off = 0.37 * d;
  const std::string e = std::to_string(-0.2 + off) + ", " + std::to_string(0.2 + off);
  const Scenario sc = map_scenario("  maps:\n    - {name: h, type: horizontal, height: 0.5, extent: [" + e + ", " + e +
                                   "], resolution: 201, fields: [sigma_min, sign_det_L, cyl_distance]}\n");
  const MapSpec m = maps_of(sc).at(0);
  const EvalContext ctx = make_eval_context(sc);
  SampleEvaluator ev(m, ctx, std::nullopt);
  const std::size_t n = m.grid.size();
  std::vector<double> smin(n), sign(n), dist(n), v(3);
  for (std::size_t i = 0; i < n; ++i) {
    ev.evaluate(i, v.data());
    smin[i] = v[0], sign[i] = v[1], dist[i] = v[2];
  }
  // The 300 smallest σ_min (about half the nodes within one spacing of the circle: 2·2πr/d ≈ 610).
  std::vector<std::size_t> idx(n);
  for (std::size_t i = 0; i < n; ++i) idx[i] = i;
  std::partial_sort(idx.begin(), idx.begin() + 300, idx.end(), [&](auto a, auto b) { return smin[a] < smin[b]; });
  for (int k = 0; k < 300; ++k) EXPECT_LE(std::abs(dist[idx[k]]), d) << "sample " << idx[k];
  // sign(det L) against the analytic side of the cylinder (ρ < r inside: det > 0), at every node, and so the
  // flips between neighbours are exactly the crossings of the circle.
  const Cylinder cyl = singularity_cylinder(sc.points);
  int flips = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3 c = m.grid.position(i);
    EXPECT_EQ(sign[i], cyl.signed_distance(c) < 0 ? 1.0 : -1.0) << "sample " << i;
    if (i % 201 != 200) flips += sign[i] != sign[i + 1];
  }
  // Each grid row that crosses the circle does so twice: rows with |v − c_y| < r.
  int crossing_rows = 0;
  for (int r = 0; r < 201; ++r) crossing_rows += std::abs(m.grid.b.at(r) - cyl.center.y()) < cyl.radius;
  EXPECT_EQ(flips, 2 * crossing_rows);
}

TEST(MapSample, ConeAggregatesBracketTheLookAtAndAreSeeded) {
  const std::string base = "  maps:\n    - {name: c, type: box, extent: [-0.2, 0.2, -0.2, 0.2, 0.3, 0.6], resolution: [3, 3, 2], ";
  const Scenario sc = map_scenario(base + "orientation: {policy: cone, count: 16, half_angle_deg: 15, seed: 7}}\n");
  const Scenario sc0 = map_scenario(base + "orientation: {policy: cone, count: 3, half_angle_deg: 0}}\n");
  const Scenario la = map_scenario(base + "fields: [sigma_min, det_F]}\n");
  const MapSpec m = maps_of(sc).at(0), m0 = maps_of(sc0).at(0), ml = maps_of(la).at(0);
  const EvalContext ctx = make_eval_context(sc);
  SampleEvaluator ev(m, ctx, std::nullopt), ev0(m0, ctx, std::nullopt), evl(ml, ctx, std::nullopt);
  std::vector<double> v(ev.field_count()), w(ev.field_count()), v0(ev0.field_count()), vl(2);
  for (std::uint64_t i = 0; i < m.grid.size(); ++i) {
    ev.evaluate(i, v.data());
    ev.evaluate(i, w.data());
    for (std::size_t k = 0; k < v.size(); ++k) EXPECT_TRUE(v[k] == w[k] || (std::isnan(v[k]) && std::isnan(w[k])));
    EXPECT_LE(v[col(m, "sigma_min_min")], v[col(m, "sigma_min_mean")]);
    EXPECT_LE(v[col(m, "sigma_min_mean")], v[col(m, "sigma_min_max")]);
    EXPECT_LT(v[col(m, "sigma_min_min")], v[col(m, "sigma_min_max")]);  // σ_min depends on the orientation
    EXPECT_EQ(v[col(m, "n_valid")], 16);
    // The rank (and sign of det L) depends on the centre only: equal across the cone.
    EXPECT_EQ(v[col(m, "rank_min")], v[col(m, "rank_max")]);
    // A zero half-angle reproduces the look-at numbers (to the rounding of the rotation build).
    evl.evaluate(i, vl.data());
    ev0.evaluate(i, v0.data());
    EXPECT_NEAR(v0[col(m0, "sigma_min_min")], vl[0], 1e-12);
    EXPECT_NEAR(v0[col(m0, "det_F_max")], vl[1], 1e-9 * vl[1]);
  }
}

TEST(MapSample, FieldOfViewMarksSamplesInvalid) {
  const std::string cam = "camera: {fx: 800, fy: 800, u0: 320, v0: 240, width: 640, height: 480}\n";
  // Looking straight down from 0.5 m with a fixed orientation (camera z = −world z): the points span
  // 0.17 m, the image half-width at 0.5 m is 0.5·320/800 = 0.2 m, so a camera 0.3 m off-centre loses a point.
  const Scenario sc = test::map_scenario(
      "  maps:\n    - {name: f, type: horizontal, height: 0.5, extent: [0.0, 0.3, 0.0, 0.0], resolution: [2, 1], fov: true,"
      " orientation: {policy: fixed, quaternion: [0, 1, 0, 0]}, fields: [in_fov, valid, sigma_min]}\n",
      cam);
  const MapSpec m = maps_of(sc).at(0);
  const EvalContext ctx = make_eval_context(sc);
  SampleEvaluator ev(m, ctx, sc.camera);
  double v[3];
  const int fov = col(m, "in_fov"), valid = col(m, "valid"), smin = col(m, "sigma_min");
  ev.evaluate(0, v);
  EXPECT_EQ(v[fov], 1.0);
  EXPECT_EQ(v[valid], 1.0);
  ev.evaluate(1, v);
  EXPECT_EQ(v[fov], 0.0);
  EXPECT_EQ(v[valid], 0.0);
  EXPECT_TRUE(std::isfinite(v[smin]));  // still computed: all points are in front
}

}  // namespace
}  // namespace vsing::map

namespace vsing::map {
namespace {

// Issue 30: a four-point map carries the distance to the singular set: the IJCV 2021 scene 1's two exact
// centres (Pascual-Escudero et al.: C = (1.009595331, -0.082319529, 2.504038525) and its mirror 2O − C =
// (-0.009595331, -0.117680471, 0.395961475)); the field is the distance to the nearer, checked by hand.
TEST(MapSample, FourPointMapsCarryTheDistanceToTheSingularCentres) {
  const Scenario sc = parse_scenario(
      "name: t4\npoints:\n  - [0.0, 0.0, 0.0]\n  - [1.0, 0.0, 0.0]\n  - [0.6, 0.4, 0.0]\n  - [0.3, 0.9, 0.3]\n"
      "sweep:\n  maps:\n    - {name: h, type: horizontal, height: 2.5, extent: [0.5, 1.5, -0.5, 0.5], resolution: 5,"
      " fields: [sigma_min, singular_distance]}\n",
      "t4.yaml");
  const MapSpec m = maps_of(sc).at(0);
  const EvalContext ctx = make_eval_context(sc);
  ASSERT_EQ(ctx.singular.kind, SingularLocus::Kind::Points);
  ASSERT_EQ(ctx.singular.centres.size(), 2u);
  const Vec3 C(1.009595331, -0.082319529, 2.504038525), M(-0.009595331, -0.117680471, 0.395961475);
  SampleEvaluator ev(m, ctx, std::nullopt);
  std::vector<double> v(ev.field_count());
  ASSERT_EQ(col(m, "singular_distance"), 1);
  for (std::uint64_t i = 0; i < m.grid.size(); ++i) {
    const Vec3 c = ev.evaluate(i, v.data());
    EXPECT_NEAR(v[1], std::min((c - C).norm(), (c - M).norm()), 1e-8) << i;  // centres published to 9 decimals
  }
  // Three points keep the signed cylinder distance under its own name; n >= 4 has no cyl_distance.
  const auto f4 = available_fields(m.grid, m.orientation, false, 4, true);
  EXPECT_NE(std::find(f4.begin(), f4.end(), "singular_distance"), f4.end());
  EXPECT_EQ(std::find(f4.begin(), f4.end(), "cyl_distance"), f4.end());
}

}  // namespace
}  // namespace vsing::map
