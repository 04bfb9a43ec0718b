// Golden values of the core: an independent numpy implementation (data/golden/core_golden.csv, see
// data/golden/README.md) and hand-computed cases.
#include <gtest/gtest.h>

#include <cmath>

#include "vsing/core/evaluate.h"
#include "vsing/core/interaction.h"
#include "vsing/io/csv.h"
#include "vsing/io/pose_csv.h"
#include "support/test_paths.h"

using namespace vsing;

namespace {
const std::string kGolden = std::string(VSING_TEST_DATA_DIR) + "/golden/";
}

TEST(Golden, CoreMatchesTheIndependentNumpyImplementation) {
  const Points3 pts = read_points_csv(kGolden + "core_golden_points.csv");
  bool has_id = false;
  const auto poses = read_poses_csv(kGolden + "core_golden_poses.csv", &has_id);
  const CsvTable ref = CsvTable::read(kGolden + "core_golden.csv");
  ASSERT_TRUE(has_id);
  ASSERT_EQ(poses.size(), ref.rows());
  EvalContext ctx;
  ctx.points = pts;
  ctx.s = VecX::Ones(6);
  ctx.singular = SingularLocus::of_cylinder(singularity_cylinder(pts));
  int on_cylinder = 0, regular = 0;
  for (std::size_t r = 0; r < ref.rows(); ++r) {
    SCOPED_TRACE(poses[r].id);
    ASSERT_EQ(ref.cell(r, ref.require("id")), poses[r].id);
    const PoseEvaluation ev = evaluate_pose(poses[r].w_T_c, ctx);
    EXPECT_NEAR(ev.cyl_distance, ref.number(r, ref.require("cyl_distance")), 1e-14);
    if (ref.cell(r, ref.require("valid")) == "0") {
      EXPECT_FALSE(ev.valid);
      continue;
    }
    ASSERT_TRUE(ev.valid);
    const double s1 = ref.number(r, ref.require("sigma_1"));
    const double s6 = ref.number(r, ref.require("sigma_6"));
    if (s6 / s1 < 1e-12) {
      // Exactly on the cylinder (d = 0): both implementations see rank 5 at rounding level.
      ++on_cylinder;
      EXPECT_LT(ev.metrics.sigma_min() / ev.metrics.sigma_max(), 1e-10);
      EXPECT_EQ(ev.metrics.rank, 5);
      for (int i = 0; i < 5; ++i)
        EXPECT_NEAR(ev.metrics.sigma[i], ref.number(r, ref.require("sigma_" + std::to_string(i + 1))), 1e-9 * s1);
      continue;
    }
    ++regular;
    // Issue #2: σ's, det L, trace to ~1e-9 relative away from the cylinder; det F and λ_min to ~1e-6.
    // Next to it (d = 1e-6) σ_min carries ε·cond ≈ 1e-16 · 1e7 relative error in either implementation.
    const double cond = s1 / s6;
    const double tol_small = std::max(1e-9, 1e-15 * cond);
    for (int i = 0; i < 6; ++i) {
      const double want = ref.number(r, ref.require("sigma_" + std::to_string(i + 1)));
      EXPECT_NEAR(ev.metrics.sigma[i], want, (i == 5 ? tol_small : 1e-9) * want) << "sigma_" << i + 1;
    }
    const double det = ref.number(r, ref.require("det_L"));
    EXPECT_NEAR(ev.metrics.det_L, det, tol_small * std::abs(det));
    EXPECT_NEAR(ev.metrics.trace_F, ref.number(r, ref.require("trace_F")), 1e-12 * ref.number(r, ref.require("trace_F")));
    EXPECT_NEAR(ev.metrics.det_F, ref.number(r, ref.require("det_F")), std::max(1e-6, 2 * tol_small) * ref.number(r, ref.require("det_F")));
    EXPECT_NEAR(ev.metrics.lambda_min_F, ref.number(r, ref.require("lambda_min_F")),
                std::max(1e-6, 2 * tol_small) * ref.number(r, ref.require("lambda_min_F")));
  }
  EXPECT_EQ(on_cylinder, 2);
  EXPECT_EQ(regular, 9);
}

TEST(Golden, EquilateralTriangleSeenFromItsAxisByHand) {
  // Equilateral triangle of circumradius r centred at the origin in z = 0, camera at (0, 0, h) looking down.
  // Every point is at depth Z = h and at image radius ρ = r/h, so by eq. (13) with σ = 1 each point adds
  //   (ρ² + 2)/h² + ρ⁴ + 3ρ² + 2
  // (eq. 13 is invariant under rotation of (x, y): x⁴ + 2x²y² + y⁴ = ρ⁴). r = 0.1, h = 0.5: ρ² = 0.04,
  // per point 8.16 + 0.0016 + 0.12 + 2 = 10.2816, trace F = 30.8448.
  // det L = (2A)² r² / h⁹ from the identity det(L)(Z1Z2Z3)³ = (2A)²(r² − ρ_axis²) with ρ_axis = 0:
  // A = (3√3/4) r² = 0.0129903810567666, (2A)² r² = 6.75e-6, h⁹ = 1/512: det L = 3.456e-3.
  const double r = 0.1, h = 0.5;
  Points3 pts;
  for (int k = 0; k < 3; ++k) pts.emplace_back(r * std::cos(2 * M_PI * k / 3), r * std::sin(2 * M_PI * k / 3), 0.0);
  EvalContext ctx;
  ctx.points = pts;
  ctx.s = VecX::Ones(6);
  ctx.singular = SingularLocus::of_cylinder(singularity_cylinder(pts));
  const PoseEvaluation ev = evaluate_pose(look_at(Vec3(0, 0, h), Vec3::Zero()), ctx);
  ASSERT_TRUE(ev.valid);
  EXPECT_NEAR(ev.metrics.trace_F, 30.8448, 1e-12);
  EXPECT_NEAR(ev.metrics.det_L, 3.456e-3, 1e-15);
  EXPECT_NEAR(ev.cyl_distance, -0.1, 1e-15);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(ev.features.Z[i], h, 1e-15);
  // A camera on the axis sees a symmetric image: σ₁ = σ₂ (rotation about the axis is isotropic).
  EXPECT_NEAR(ev.metrics.sigma[0], ev.metrics.sigma[1], 1e-12);
}
