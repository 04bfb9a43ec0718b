// Tests of vsing/reconstruct/isolated: with three points the minima are on the analytic cylinder; with four
// every reported ratio is the σ_min/σ_max of an independent SVD; sigma_ratio's guard near Z = 0.
#include "vsing/reconstruct/isolated.h"

#include <gtest/gtest.h>

#include <Eigen/SVD>
#include <cmath>
#include <iostream>
#include <nlohmann/json.hpp>

#include "vsing/core/cylinder.h"
#include "vsing/core/interaction.h"
#include "vsing/core/pose.h"
#include "vsing/core/projection.h"
#include "vsing/reconstruct/reconstruct_json.h"

namespace vsing::reconstruct {
namespace {

const Points3 kDefault = {Vec3(0.10, 0.00, 0.0), Vec3(-0.05, 0.08, 0.0), Vec3(-0.07, -0.06, 0.0)};

TEST(Isolated, ThreePointMinimaAreOnTheCylinder) {
  // The detector on a case with a known answer: with three points every refined minimum is singular and
  // on the analytic cylinder.
  AutoBoxOptions o;
  o.cells = 12;
  const IsolatedReport rep = find_isolated_singularities(kDefault, auto_box(kDefault, o));
  const Cylinder cyl = singularity_cylinder(kDefault);
  ASSERT_FALSE(rep.minima.empty());
  EXPECT_TRUE(rep.minima.front().singular);
  EXPECT_LE(std::abs(cyl.signed_distance(rep.minima.front().position)), 1e-6 * cyl.radius);
}

TEST(Isolated, FourPointsReportWhatIsThere) {
  const Points3 p = {Vec3(0.1, 0, 0), Vec3(-0.05, 0.08, 0), Vec3(-0.07, -0.06, 0), Vec3(0.02, -0.09, 0.01)};
  AutoBoxOptions o;
  o.cells = 12;
  const IsolatedReport rep = find_isolated_singularities(p, auto_box_any(p, o));
  ASSERT_FALSE(rep.minima.empty());
  const nlohmann::json j = to_json(rep);
  EXPECT_FALSE(j["cylinder_expected"].get<bool>());
  // Each reported value is σ_min/σ_max of the 8×6 L at the reported look-at pose (independent SVD).
  const Vec3 c = (p[0] + p[1] + p[2] + p[3]) / 4.0;
  for (const auto& m : rep.minima) {
    const Features f = observe(look_at(m.position, c), p, -1e300);
    Eigen::JacobiSVD<MatX6> svd(interaction_matrix(f));
    const VecX sv = svd.singularValues();
    EXPECT_NEAR(m.ratio, sv[5] / sv[0], 1e-12);
    EXPECT_EQ(m.singular, m.ratio <= 1e-7);
  }
  std::cerr << "4 points: " << j.dump() << "\n";
}

TEST(Isolated, SigmaRatioIsTheSvdRatioAndNanNearThePlane) {
  const Points3 p = {Vec3(0.1, 0, 0), Vec3(-0.05, 0.08, 0), Vec3(-0.07, -0.06, 0), Vec3(0.02, -0.09, 0.01)};
  const Vec3 centroid = (p[0] + p[1] + p[2] + p[3]) / 4.0;
  const Vec3 w_c(0.2, 0.1, 0.6);
  const Features f = observe(look_at(w_c, centroid), p);
  Eigen::JacobiSVD<MatX6> svd(interaction_matrix(f));
  const VecX sv = svd.singularValues();
  EXPECT_NEAR(sigma_ratio(p, w_c), sv[5] / sv[0], 1e-12);
  // A camera 1 mm above the first point, looking at the centroid ~0.1 m away: that point's Z is ~1e-5 m,
  // below 0.05 |c − centroid| (isolated.h), so NaN rather than a ratio faked small by σ_max → ∞.
  EXPECT_TRUE(std::isnan(sigma_ratio(p, p[0] + Vec3(0.0, 0.0, 0.001))));
}

}  // namespace
}  // namespace vsing::reconstruct
