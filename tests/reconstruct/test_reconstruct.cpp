// Accuracy of the whole reconstruction against the analytic cylinder (Michel & Rives; core
// singularity_cylinder): default scenario, random triangles of every kind, degenerate input, map files.
#include "vsing/reconstruct/reconstruct.h"

#include <gtest/gtest.h>

#include <random>

#include "vsing/io/scenario.h"
#include "vsing/reconstruct/compare.h"

namespace vsing::reconstruct {
namespace {

// The accuracy targets for the polished fit.
constexpr double kRadiusRel = 1e-4, kAngleDeg = 0.01, kOffsetRel = 1e-4;

void expect_accurate(const Reconstruction& r, const std::string& what) {
  ASSERT_TRUE(r.polished.found) << what << ": " << r.polished.note;
  ASSERT_TRUE(r.analytic.has_value());
  const Vec3 at = r.box.origin + r.box.w_R_b * (0.5 * r.box.extent());
  const CylinderComparison c = compare_cylinders(r.polished.cylinder, *r.analytic, at);
  EXPECT_LE(c.radius_rel, kRadiusRel) << what;
  EXPECT_LE(c.axis_angle_deg, kAngleDeg) << what;
  EXPECT_LE(c.axis_offset, kOffsetRel * r.analytic->radius) << what;
  std::cerr << what << ": samples " << r.samples.size() << " radius_rel " << c.radius_rel << " angle "
            << c.axis_angle_deg << " offset/r " << c.axis_offset / r.analytic->radius
            << "  cgal " << (r.cgal.found ? compare_cylinders(r.cgal.cylinder, *r.analytic, at).radius_rel : -1)
            << " pcl " << (r.pcl.found ? compare_cylinders(r.pcl.cylinder, *r.analytic, at).radius_rel : -1)
            << " t " << r.seconds_total << "\n";
}

TEST(Reconstruct, DefaultScenario) {
  const Scenario sc = load_scenario(default_scenario_path());
  ReconstructOptions o;
  const Reconstruction r = reconstruct_from_points(sc.points, o);
  expect_accurate(r, "default");
  EXPECT_TRUE(r.cgal.found) << r.cgal.note;
  EXPECT_TRUE(r.pcl.found) << r.pcl.note;
}

}  // namespace
}  // namespace vsing::reconstruct
