// Raw RANSAC fits (CGAL Efficient_RANSAC, PCL SAC cylinder) on Brent-polished singular samples, PCL normal
// estimation, and the clipped cylinder mesh written through CGAL's Surface_mesh.
#include "vsing/reconstruct/cylinder_fit.h"

#include <gtest/gtest.h>

#include <fstream>

#include "support/run_command.h"
#include "vsing/reconstruct/compare.h"

namespace vsing::reconstruct {
namespace {

const Points3 kTilted = {Vec3(1.1, 0.2, 3.0), Vec3(0.7, 0.5, 3.1), Vec3(0.8, -0.1, 2.7)};

SingularSamples exact_samples(const SweepBox& box) {
  const GridField g = sample_signed_field(kTilted, box);
  const ScalarField exact = [](const Vec3& c) { return signed_field(kTilted, c); };
  return zero_crossings(g, &exact);
}

SweepBox world_box(int cells) {
  AutoBoxOptions o;
  o.cells = cells;
  o.frame = BoxFrame::World;
  return auto_box(kTilted, o);
}

RansacOptions options_for(const SweepBox& b) {
  RansacOptions o;
  o.epsilon = 0.25 * b.step.minCoeff();
  o.cluster_epsilon = 3 * b.step.minCoeff();
  o.max_radius = b.extent().norm();
  return o;
}

TEST(RansacFits, CgalAndPclFindTheCylinder) {
  const SweepBox box = world_box(24);
  const SingularSamples s = exact_samples(box);
  const Cylinder ref = singularity_cylinder(kTilted);
  const Vec3 at = box.origin + 0.5 * box.extent();
  const CylinderFit cg = fit_cgal_ransac(s, options_for(box));
  ASSERT_TRUE(cg.found) << cg.note;
  const CylinderComparison a = compare_cylinders(cg.cylinder, ref, at);
  // Exact samples: CGAL fits from a minimal sample of two points with normals and keeps it (no least
  // squares): its error is that of the sample normals (central differences, ~1e-9) — bound 1e-6.
  EXPECT_LE(a.radius_rel, 1e-6);
  EXPECT_LE(a.axis_angle_deg, 1e-4);
  EXPECT_GE(cg.inliers, s.size() * 9 / 10);
  const CylinderFit pc = fit_pcl_sac(s, options_for(box));
  ASSERT_TRUE(pc.found) << pc.note;
  const CylinderComparison b = compare_cylinders(pc.cylinder, ref, at);
  // PCL refines in float on centred samples: ~1e-7 relative (its float arithmetic: ~1.2e-7 relative per operation).
  EXPECT_LE(b.radius_rel, 1e-5);
  EXPECT_LE(b.axis_angle_deg, 1e-3);
  EXPECT_LE(b.axis_offset, 1e-5 * ref.radius);
  EXPECT_EQ(pc.inliers, s.size());
}

TEST(RansacFits, Deterministic) {
  const SweepBox box = world_box(16);
  const SingularSamples s = exact_samples(box);
  const CylinderFit a = fit_cgal_ransac(s, options_for(box)), b = fit_cgal_ransac(s, options_for(box));
  ASSERT_TRUE(a.found && b.found);
  EXPECT_EQ(a.cylinder.radius, b.cylinder.radius);
  EXPECT_EQ(a.cylinder.axis, b.cylinder.axis);
  const CylinderFit c = fit_pcl_sac(s, options_for(box)), d = fit_pcl_sac(s, options_for(box));
  ASSERT_TRUE(c.found && d.found);
  EXPECT_EQ(c.cylinder.radius, d.cylinder.radius);
}

TEST(RansacFits, NoNormalsIsReportedNotThrown) {
  SingularSamples s = exact_samples(world_box(12));
  s.normals.clear();
  const CylinderFit f = fit_cgal_ransac(s, RansacOptions{});
  EXPECT_FALSE(f.found);
  EXPECT_EQ(f.note, "no normals");
}

TEST(PclNormals, RadialOnTheCylinder) {
  const SingularSamples s = exact_samples(world_box(32));
  const Cylinder ref = singularity_cylinder(kTilted);
  const Points3 n = estimate_normals_pcl(s.points, 16);
  ASSERT_EQ(n.size(), s.size());
  int good = 0;
  for (std::size_t i = 0; i < n.size(); ++i) {
    const Vec3 radial = (s.points[i] - ref.axis_point(s.points[i])).normalized();
    good += std::abs(radial.dot(n[i])) > 0.98;  // PCA of 16 neighbours on a curved surface: within ~11°
  }
  EXPECT_GE(good, static_cast<int>(0.95 * static_cast<double>(n.size())));
}

TEST(CylinderMesh, ClippedToTheBoxAndOnTheSurface) {
  const Cylinder c = singularity_cylinder(kTilted);
  const SweepBox box = world_box(10);
  const TriangleMesh m = cylinder_mesh_in_box(c, box, 96);
  ASSERT_GT(m.faces.size(), 100u);
  for (const Vec3& v : m.vertices) {
    EXPECT_TRUE(box.contains(v, 1e-9));
    // Vertices are on the circle or on chords of it (clip points on facet edges): 0 ≥ d ≥ −r(1 − cos(π/96)).
    const double d = c.signed_distance(v);
    EXPECT_LE(d, 1e-12);
    EXPECT_GE(d, -c.radius * (1 - std::cos(M_PI / 96)) - 1e-12);
  }
}

TEST(CylinderMesh, AreaOfAFullTube) {
  // Plane-frame box: the tube of height (h_max − h_min) r lies inside whole; the 128-gon prism's lateral
  // area is 128 · 2 r sin(π/128) · H.
  AutoBoxOptions o;
  o.cells = 8;
  const SweepBox box = auto_box(kTilted, o);
  const Cylinder c = singularity_cylinder(kTilted);
  const TriangleMesh m = cylinder_mesh_in_box(c, box, 128);
  double area = 0;
  for (const auto& f : m.faces)
    area += 0.5 * (m.vertices[f[1]] - m.vertices[f[0]]).cross(m.vertices[f[2]] - m.vertices[f[0]]).norm();
  const double H = (o.h_max - o.h_min) * c.radius;
  EXPECT_NEAR(area, 128 * 2 * c.radius * std::sin(M_PI / 128) * H, 1e-9 * c.radius * H);
}

TEST(CylinderMesh, WritesPlyAndOff) {
  test::TempDir tmp;
  const TriangleMesh m = cylinder_mesh_in_box(singularity_cylinder(kTilted), world_box(10), 32);
  write_mesh_ply_off(m, tmp / "m.ply", tmp / "m.off");
  std::ifstream off(tmp / "m.off");
  std::string magic;
  std::size_t nv = 0, nf = 0;
  off >> magic >> nv >> nf;
  EXPECT_EQ(magic, "OFF");
  EXPECT_EQ(nv, m.vertices.size());
  EXPECT_EQ(nf, m.faces.size());
  const std::string ply = test::slurp(tmp / "m.ply");
  EXPECT_NE(ply.find("element vertex " + std::to_string(m.vertices.size())), std::string::npos);
  EXPECT_NE(ply.find("element face " + std::to_string(m.faces.size())), std::string::npos);
}

}  // namespace
}  // namespace vsing::reconstruct
