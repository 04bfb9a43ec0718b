// Singular samples: Brent's root, zero crossings of g on grid edges (on the surface to rounding), the cubic
// polish without the model, σ_min valleys, and grids recognized in point clouds.
#include "vsing/reconstruct/singular_samples.h"

#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <numeric>
#include <random>

#include "support/random_scene.h"
#include "vsing/core/interaction.h"
#include "vsing/core/metrics.h"
#include "vsing/io/input_error.h"

namespace vsing::reconstruct {
namespace {

const Points3 kTilted = {Vec3(1.1, 0.2, 3.0), Vec3(0.7, 0.5, 3.1), Vec3(0.8, -0.1, 2.7)};

TEST(BrentRoot, KnownRoots) {
  // Dottie number: the root of cos x − x (0.739085133215160641655…, a classical constant).
  auto f = [](double x) { return std::cos(x) - x; };
  EXPECT_NEAR(brent_root(f, 0, 1, f(0), f(1), 1e-15), 0.7390851332151607, 1e-15);
  auto g = [](double x) { return (x - 0.3) * (x + 2) * (x + 3); };
  EXPECT_NEAR(brent_root(g, 0, 1, g(0), g(1), 1e-15), 0.3, 1e-15);
  EXPECT_EQ(brent_root(g, 0.3, 1, 0.0, g(1), 1e-15), 0.3);  // a bracket end that is a root
}

void expect_on_cylinder(const SingularSamples& s, const Cylinder& cyl, double dist_tol, double normal_tol_rad) {
  ASSERT_GT(s.size(), 100u);
  ASSERT_EQ(s.normals.size(), s.size());
  double worst_d = 0, worst_n = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    worst_d = std::max(worst_d, std::abs(cyl.signed_distance(s.points[i])));
    const Vec3 radial = (s.points[i] - cyl.axis_point(s.points[i])).normalized();
    worst_n = std::max(worst_n, std::acos(std::min(1.0, std::abs(radial.dot(s.normals[i])))));
  }
  EXPECT_LE(worst_d, dist_tol);
  EXPECT_LE(worst_n, normal_tol_rad);
}

TEST(ZeroCrossings, BrentSamplesLieOnTheCylinder) {
  const Cylinder cyl = singularity_cylinder(kTilted);
  AutoBoxOptions o;
  o.cells = 24;
  o.frame = BoxFrame::World;  // edges cross the tilted cylinder obliquely
  const GridField g = sample_signed_field(kTilted, o.frame == BoxFrame::World ? auto_box(kTilted, o) : SweepBox{});
  const ScalarField exact = [](const Vec3& c) { return signed_field(kTilted, c); };
  const SingularSamples s = zero_crossings(g, &exact);
  EXPECT_EQ(s.method, "zero_crossing_brent");
  // Brent to 1e-12 of an edge, g evaluated to ~1e-13 relative: distances at the 1e-12 r level.
  expect_on_cylinder(s, cyl, 1e-10 * cyl.radius, 1e-6);
  // Every sample is on a grid edge: two of its three box coordinates are grid lines.
  for (std::size_t i = 0; i < s.size(); i += 37) {
    const Vec3 b = g.box.w_R_b.transpose() * (s.points[i] - g.box.origin);
    int on_lines = 0;
    for (int k = 0; k < 3; ++k) {
      const double q = b[k] / g.box.step[k];
      on_lines += std::abs(q - std::round(q)) < 1e-9;
    }
    EXPECT_GE(on_lines, 2) << i;
  }
}

TEST(ZeroCrossings, CubicPolishIsExactForG) {
  // Along any line ρ² is quadratic, so g = (2A)²(r² − ρ²) is a quadratic in the edge parameter: the cubic
  // through four grid values reproduces it and its root exactly (edges at the box border fall back to the
  // linear guess, so only interior edges are checked).
  const Cylinder cyl = singularity_cylinder(kTilted);
  AutoBoxOptions o;
  o.cells = 24;
  o.frame = BoxFrame::World;
  const GridField g = sample_signed_field(kTilted, auto_box(kTilted, o));
  const SingularSamples s = zero_crossings(g, nullptr);
  EXPECT_EQ(s.method, "zero_crossing_cubic");
  const double h = g.box.step.maxCoeff();
  std::size_t interior = 0;
  double worst = 0, worst_n = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const Vec3 b = g.box.w_R_b.transpose() * (s.points[i] - g.box.origin);
    if ((b.array() < 1.5 * h).any() || ((g.box.extent() - b).array() < 1.5 * h).any()) continue;
    ++interior;
    worst = std::max(worst, std::abs(cyl.signed_distance(s.points[i])));
    const Vec3 radial = (s.points[i] - cyl.axis_point(s.points[i])).normalized();
    worst_n = std::max(worst_n, std::acos(std::min(1.0, std::abs(radial.dot(s.normals[i])))));
  }
  ASSERT_GT(interior, 100u);
  EXPECT_LE(worst, 1e-9 * cyl.radius);
  // Grid-difference normals: g is quadratic, so central differences are exact and linear interpolation of
  // the gradient (linear in position) too; one-sided differences only at the border.
  EXPECT_LE(worst_n, 1e-6);
}

TEST(ZeroCrossings, SameSamplesForAnyThreadCount) {
  AutoBoxOptions o;
  o.cells = 16;
  const GridField g = sample_signed_field(kTilted, auto_box(kTilted, o));
  const ScalarField exact = [](const Vec3& c) { return signed_field(kTilted, c); };
  const SingularSamples many = zero_crossings(g, &exact);
  SingularSamples one;
  {
    tbb::global_control gc(tbb::global_control::max_allowed_parallelism, 1);
    one = zero_crossings(g, &exact);
  }
  ASSERT_EQ(many.size(), one.size());
  for (std::size_t i = 0; i < many.size(); ++i) EXPECT_EQ(many.points[i], one.points[i]) << i;
}

GridField sigma_min_grid(const Points3& p, const SweepBox& box) {
  GridField g;
  g.box = box;
  g.value.resize(box.size());
  const Vec3 c = (p[0] + p[1] + p[2]) / 3.0;
  for (int k = 0; k < box.n[2]; ++k)
    for (int j = 0; j < box.n[1]; ++j)
      for (int i = 0; i < box.n[0]; ++i) {
        const Features f = observe(look_at(box.node(i, j, k), c), p, -1e300);
        g.value[box.index(i, j, k)] = compute_metrics3(interaction_matrix3(f), Vec6::Ones()).sigma_min();
      }
  return g;
}

TEST(SigmaMinValleys, NearTheCylinder) {
  const Cylinder cyl = singularity_cylinder(kTilted);
  AutoBoxOptions o;
  o.cells = 40;
  o.frame = BoxFrame::World;
  const GridField g = sigma_min_grid(kTilted, auto_box(kTilted, o));
  const SingularSamples s = sigma_min_valleys(g);
  ASSERT_GT(s.size(), 200u);
  const double h = g.box.step.maxCoeff();
  std::vector<double> d;
  for (const Vec3& q : s.points) d.push_back(std::abs(cyl.signed_distance(q)));
  std::sort(d.begin(), d.end());
  // σ_min ≈ c|d| near the surface: unfolded into a signed function (sign flipped past the crossing) and
  // polished by a cubic, the samples are off by the cubic's error where c varies along the line. Measured
  // here (40 cells, world box): median 6e-5 h, 95 % 9e-4 h, max 0.14 h (lines grazing the cylinder).
  EXPECT_LE(d[d.size() / 2], 5e-4 * h);
  EXPECT_LE(d[d.size() * 95 / 100], 5e-3 * h);
  EXPECT_LE(d.back(), 0.5 * h);
  std::cerr << "valley: n " << s.size() << " median/h " << d[d.size() / 2] / h << " p95/h " << d[d.size() * 95 / 100] / h
            << " max/h " << d.back() / h << "\n";
}

TEST(GridFromCloud, RecognizesAGridWithMissingNodes) {
  SweepBox b;
  b.origin = Vec3(-1.5, 2.0, 0.25);
  b.step = Vec3(0.1, 0.05, 0.2);
  b.n = Eigen::Vector3i(7, 5, 4);
  PointCloud c;
  c.field_names = {"a", "g"};
  std::vector<int> order(static_cast<int>(b.size()));
  std::iota(order.begin(), order.end(), 0);
  std::mt19937 rng(5);
  std::shuffle(order.begin(), order.end(), rng);
  for (int idx : order) {
    if (idx == 17) continue;  // a missing node
    const int i = idx % 7, j = (idx / 7) % 5, k = idx / 35;
    const double v[2] = {0.0, static_cast<double>(idx)};
    c.add(b.node(i, j, k), v);
  }
  const GridField g = grid_from_cloud(c, 1, "mem");
  EXPECT_EQ(g.box.n, b.n);
  EXPECT_LE((g.box.origin - b.origin).norm(), 1e-6);
  EXPECT_LE((g.box.step - b.step).norm(), 1e-6);
  for (int idx = 0; idx < static_cast<int>(b.size()); ++idx) {
    if (idx == 17) EXPECT_TRUE(std::isnan(g.value[17]));
    else EXPECT_EQ(g.value[static_cast<std::size_t>(idx)], idx);
  }
}

TEST(GridFromCloud, ScatteredCloudIsAnError) {
  PointCloud c;
  c.field_names = {"g"};
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> u(0, 1);
  for (int i = 0; i < 500; ++i) {
    const double v = u(rng);
    c.add(Vec3(u(rng), u(rng), u(rng)), &v);
  }
  try {
    grid_from_cloud(c, 0, "scattered.csv");
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "scattered.csv");
    EXPECT_NE(std::string(e.what()).find("regular grid"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace vsing::reconstruct
