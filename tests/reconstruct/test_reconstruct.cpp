// Accuracy of the whole reconstruction against the analytic cylinder (Michel & Rives; core
// singularity_cylinder): default scenario, random triangles of every kind, degenerate input, map files.
#include "vsing/reconstruct/reconstruct.h"

#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <Eigen/Geometry>
#include <random>
#include <nlohmann/json.hpp>

#include "support/run_command.h"
#include "vsing/core/interaction.h"
#include "vsing/core/metrics.h"

#include "vsing/config/scenario.h"
#include "vsing/reconstruct/compare.h"
#include "vsing/reconstruct/reconstruct_json.h"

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


struct Shape {
  const char* name;
  Vec2 a, b, c;
};
// Triangles in their own plane: acute, obtuse, nearly degenerate (flat: r = 12.5 sides; sliver: one side
// 2e-3 of the others; very flat: r = 1250 sides, the triangle far below the grid step — measured errors
// 1e-9, as L's determinant loses digits there, still 1e5 below the targets).
const Shape kShapes[] = {{"acute", {0, 0}, {1, 0}, {0.45, 0.8}},
                         {"obtuse", {0, 0}, {1, 0}, {0.2, 0.15}},
                         {"flat", {0, 0}, {1, 0}, {0.5, 0.01}},
                         {"sliver", {0, 0}, {1, 0}, {1.0, 0.002}},
                         {"very_flat", {0, 0}, {1, 0}, {0.5, 1e-4}}};

TEST(Reconstruct, RandomTrianglesAnyPlaneScaleAndPlace) {
  std::mt19937 rng(2024);
  std::normal_distribution<double> g(0, 1);
  int run = 0;
  for (const Shape& sh : kShapes)
    for (double scale : {1e-3, 1.0, 1e3}) {
      Eigen::Quaterniond q(g(rng), g(rng), g(rng), g(rng));
      q.normalize();
      const Vec3 offset = scale * Vec3(3 + g(rng), -2 + g(rng), 1.5 + g(rng));  // not at the origin, not z = 0
      Points3 p;
      for (const Vec2& v : {sh.a, sh.b, sh.c}) p.push_back(offset + q * Vec3(scale * v.x(), scale * v.y(), 0));
      ReconstructOptions o;
      o.box.cells = 24;  // enough: the samples are on the surface whatever the grid
      o.box.frame = (run++ % 2) ? BoxFrame::World : BoxFrame::Plane;
      const Reconstruction r = reconstruct_from_points(p, o);
      expect_accurate(r, std::string(sh.name) + " scale " + std::to_string(scale) +
                             (o.box.frame == BoxFrame::World ? " world" : " plane"));
    }
}

TEST(Reconstruct, DegeneratePointsAreAClearError) {
  ReconstructOptions o;
  try {
    reconstruct_from_points({Vec3(0, 0, 1), Vec3(1, 1, 1), Vec3(3, 3, 1)}, o);
    FAIL();
  } catch (const GeometryError& e) {
    EXPECT_NE(std::string(e.what()).find("collinear"), std::string::npos) << e.what();
  }
  try {
    reconstruct_from_points({Vec3(0, 0, 1), Vec3(1, 1, 1), Vec3(0, 0, 1)}, o);
    FAIL();
  } catch (const GeometryError& e) {
    EXPECT_NE(std::string(e.what()).find("coincide"), std::string::npos) << e.what();
  }
  EXPECT_THROW(reconstruct_from_points({Vec3(0, 0, 0), Vec3(1, 0, 0)}, o), GeometryError);
}

/// A map's samples on a world grid around the default points: x, y, z and the chosen fields.
PointCloud map_cloud(const Points3& p, int cells, const std::vector<std::string>& fields) {
  AutoBoxOptions bo;
  bo.cells = cells;
  bo.frame = BoxFrame::World;
  const SweepBox b = auto_box(p, bo);
  PointCloud c;
  c.field_names = fields;
  const Vec3 centroid = (p[0] + p[1] + p[2]) / 3.0;
  std::vector<double> v(fields.size());
  for (int k = 0; k < b.n[2]; ++k)
    for (int j = 0; j < b.n[1]; ++j)
      for (int i = 0; i < b.n[0]; ++i) {
        const Vec3 w = b.node(i, j, k);
        Features f;
        // As a map does: a pose with a point behind the camera is invalid (NaN).
        const bool valid = try_observe(look_at(w, centroid), p, f, 0.0);
        const Metrics m = valid ? compute_metrics3(interaction_matrix3(f), Vec6::Ones()) : Metrics{};
        for (std::size_t q = 0; q < fields.size(); ++q)
          v[q] = !valid ? std::nan("") : fields[q] == "g" ? signed_field(p, w) : fields[q] == "det_L" ? m.det_L : m.sigma_min();
        c.add(w, v.data());
      }
  return c;
}

const Points3 kDefault = {Vec3(0.10, 0.00, 0.0), Vec3(-0.05, 0.08, 0.0), Vec3(-0.07, -0.06, 0.0)};

TEST(ReconstructFromCloud, SignedFieldFileWithAndWithoutTheModel) {
  test::TempDir tmp;
  write_cloud_csv(tmp / "map.csv", map_cloud(kDefault, 32, {"sigma_min", "g"}));
  write_pcd(tmp / "map.pcd", map_cloud(kDefault, 32, {"g"}));
  ReconstructOptions o;
  // With the points: Brent on the model's g along each edge of the file's grid.
  const Reconstruction a = reconstruct_from_cloud(read_sample_cloud(tmp / "map.csv"), "map.csv", kDefault, o);
  EXPECT_EQ(a.samples.method, "zero_crossing_brent");
  EXPECT_EQ(a.field, "g");
  expect_accurate(a, "csv + points");
  // Without: the cubic through four float values along the edge (exact for g up to float rounding, 1e-7).
  Reconstruction b = reconstruct_from_cloud(read_sample_cloud(tmp / "map.pcd"), "map.pcd", std::nullopt, o);
  EXPECT_EQ(b.samples.method, "zero_crossing_cubic");
  EXPECT_FALSE(b.analytic.has_value());
  b.analytic = singularity_cylinder(kDefault);
  expect_accurate(b, "pcd alone");
}

TEST(ReconstructFromCloud, OrientationDependentDetLAlone) {
  // det L = g / (Z1 Z2 Z3)³ under the map's look-at policy: same zero set, but next to the points' plane
  // (heights from 0.2 r) the depths change by O(1) over a grid step and det L by large factors, so neither
  // the cubic nor the linear polish is accurate there. Stated accuracy for det L alone (no --points):
  // radius 5e-3 rel, axis 0.3°, offset 3e-3 r with 32 cells (measured 1.6e-3, 0.1°, 7.6e-4 r). With the
  // points given, the model's g is used along the edges and the strict targets hold (test above).
  ReconstructOptions o;
  o.field = "det_L";
  Reconstruction r = reconstruct_from_cloud(map_cloud(kDefault, 32, {"det_L", "sigma_min"}), "mem", std::nullopt, o);
  EXPECT_EQ(r.samples.method, "zero_crossing_cubic");
  r.analytic = singularity_cylinder(kDefault);
  ASSERT_TRUE(r.polished.found);
  const CylinderComparison c = compare_cylinders(r.polished.cylinder, *r.analytic, r.box.origin + 0.5 * r.box.extent());
  EXPECT_LE(c.radius_rel, 5e-3);
  EXPECT_LE(c.axis_angle_deg, 0.3);
  EXPECT_LE(c.axis_offset, 3e-3 * r.analytic->radius);
}

TEST(ReconstructFromCloud, SigmaMinGridValleys) {
  // σ_min alone (no sign): valleys unfolded into a signed cubic. Stated accuracy for this input:
  // radius 1e-4 rel, axis 0.01°, offset 1e-4 r with 48 cells (measured 4e-6, 3e-4°, 2.5e-6 r).
  ReconstructOptions o;
  Reconstruction r = reconstruct_from_cloud(map_cloud(kDefault, 48, {"sigma_min"}), "mem", std::nullopt, o);
  EXPECT_EQ(r.samples.method, "sigma_min_valley");
  r.analytic = singularity_cylinder(kDefault);
  ASSERT_TRUE(r.polished.found);
  const Vec3 at = r.box.origin + 0.5 * r.box.extent();
  const CylinderComparison c = compare_cylinders(r.polished.cylinder, *r.analytic, at);
  std::cerr << "sigma valleys: n " << r.samples.size() << " radius_rel " << c.radius_rel << " angle " << c.axis_angle_deg
            << " offset/r " << c.axis_offset / r.analytic->radius << "\n";
  EXPECT_LE(c.radius_rel, 1e-4);
  EXPECT_LE(c.axis_angle_deg, 0.01);
  EXPECT_LE(c.axis_offset, 1e-4 * r.analytic->radius);
}

TEST(ReconstructFromCloud, ScatteredSigmaMinThreshold) {
  // A scattered cloud (no grid): the 2 % lowest σ_min, PCL normals, fits. The samples form a shell of
  // thickness ~ the threshold around the cylinder: stated accuracy radius 1 % rel, axis 1°, offset 1 % r
  // (measured with 60 000 samples: 1e-3, 0.1°, 6e-4 r).
  std::mt19937 rng(8);
  std::uniform_real_distribution<double> u(0, 1);
  AutoBoxOptions bo;
  const SweepBox b = auto_box(kDefault, bo);
  PointCloud c;
  c.field_names = {"sigma_min"};
  const Vec3 centroid = (kDefault[0] + kDefault[1] + kDefault[2]) / 3.0;
  for (int i = 0; i < 60000; ++i) {
    const Vec3 w = b.origin + b.w_R_b * b.extent().cwiseProduct(Vec3(u(rng), u(rng), u(rng)));
    const Features f = observe(look_at(w, centroid), kDefault, -1e300);
    const double s = compute_metrics3(interaction_matrix3(f), Vec6::Ones()).sigma_min();
    c.add(w, &s);
  }
  ReconstructOptions o;
  Reconstruction r = reconstruct_from_cloud(c, "mem", kDefault, o);
  EXPECT_EQ(r.samples.method, "sigma_min_threshold");
  ASSERT_NE(r.best(), nullptr);
  const Vec3 at = r.box.origin + 0.5 * r.box.extent();
  const CylinderComparison cmp = compare_cylinders(r.best()->cylinder, *r.analytic, at);
  std::cerr << "sigma threshold: n " << r.samples.size() << " fit " << r.best()->method << " radius_rel " << cmp.radius_rel
            << " angle " << cmp.axis_angle_deg << " offset/r " << cmp.axis_offset / r.analytic->radius << "\n";
  EXPECT_LE(cmp.radius_rel, 0.01);
  EXPECT_LE(cmp.axis_angle_deg, 1.0);
  EXPECT_LE(cmp.axis_offset, 0.01 * r.analytic->radius);
}

TEST(ReconstructFromCloud, NoUsableFieldIsAnInputError) {
  PointCloud c;
  c.field_names = {"trace_F"};
  const double v = 1;
  for (int i = 0; i < 10; ++i) c.add(Vec3(i, 0, 0), &v);
  try {
    reconstruct_from_cloud(c, "map.pcd", std::nullopt, ReconstructOptions{});
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "map.pcd");
    EXPECT_NE(std::string(e.what()).find("trace_F"), std::string::npos) << e.what();
  }
  ReconstructOptions o;
  o.field = "nope";
  EXPECT_THROW(reconstruct_from_cloud(c, "map.pcd", std::nullopt, o), InputError);
}

TEST(WriteReconstruction, FilesAndDistanceFields) {
  test::TempDir tmp;
  ReconstructOptions o;
  o.box.cells = 16;
  const Reconstruction r = reconstruct_from_points(kDefault, o);
  const auto outs = write_reconstruction(r, tmp.path);
  EXPECT_EQ(outs.size(), 6u);
  const PointCloud c = read_pcd(tmp / "samples.pcd");
  ASSERT_EQ(c.size(), r.samples.size());
  const int df = c.field_index("dist_fitted"), da = c.field_index("dist_analytic");
  ASSERT_GE(df, 0);
  ASSERT_GE(da, 0);
  for (std::size_t i = 0; i < c.size(); ++i) {
    EXPECT_LE(std::abs(c.field(i, static_cast<std::size_t>(df))), 1e-9);
    EXPECT_LE(std::abs(c.field(i, static_cast<std::size_t>(da))), 1e-9);
  }
  const nlohmann::json j = nlohmann::json::parse(test::slurp(tmp / "report.json"));
  EXPECT_EQ(j["result"]["fit"], "nlopt_polish");
  EXPECT_LE(j["result"]["vs_analytic"]["radius_error_rel"].get<double>(), 1e-4);
  EXPECT_TRUE(std::filesystem::exists(tmp / "cylinder_mesh.off"));
}

TEST(Reconstruct, SameReportForAnyThreadCount) {
  ReconstructOptions o;
  o.box.cells = 20;
  const Points3 p = {Vec3(1.1, 0.2, 3.0), Vec3(0.7, 0.5, 3.1), Vec3(0.8, -0.1, 2.7)};
  nlohmann::json many = to_json(reconstruct_from_points(p, o)), one;
  {
    tbb::global_control gc(tbb::global_control::max_allowed_parallelism, 1);
    one = to_json(reconstruct_from_points(p, o));
  }
  // Timings differ; everything else is bit for bit the same.
  auto strip = [](nlohmann::json j) {
    j.erase("seconds");
    for (auto& [k, f] : j["fits"].items()) f.erase("seconds");
    return j;
  };
  EXPECT_EQ(strip(many).dump(), strip(one).dump());
}

TEST(FindMapSamples, PrefersASignedFieldThenSigmaMin) {
  test::TempDir tmp;
  PointCloud a;
  a.field_names = {"sigma_min"};
  PointCloud b;
  b.field_names = {"trace_F", "det_L"};
  const double v[2] = {1, 2};
  a.add(Vec3(0, 0, 0), v);
  b.add(Vec3(0, 0, 0), v);
  write_cloud_csv(tmp / "a.csv", a);
  write_ply(tmp / "b.ply", b);
  test::write_text(tmp / "c.pcd", "not really a pcd\n");
  EXPECT_EQ(find_map_samples(tmp.path).filename(), "b.ply");                 // det_L: a signed field
  EXPECT_EQ(find_map_samples(tmp.path, "sigma_min").filename(), "a.csv");   // asked for
  EXPECT_EQ(find_map_samples(tmp / "a.csv"), tmp / "a.csv");                // a file as it is
  std::filesystem::create_directories(tmp / "empty");
  EXPECT_THROW(find_map_samples(tmp / "empty"), InputError);
}

TEST(ReconstructFromCloud, SignedFieldOnARotatedGridOrScattered) {
  const Points3 p = {Vec3(1.1, 0.2, 3.0), Vec3(0.7, 0.5, 3.1), Vec3(0.8, -0.1, 2.7)};
  // A grid in the triangle's frame (not world axes): no world grid is recognized, the k-nearest-neighbour
  // sign changes are used; with the model, Brent puts them on the surface and the strict targets hold.
  AutoBoxOptions bo;
  bo.cells = 24;
  const SweepBox b = auto_box(p, bo);
  const GridField g = sample_signed_field(p, b);
  PointCloud rot;
  rot.field_names = {"g"};
  for (int k = 0; k < b.n[2]; ++k)
    for (int j = 0; j < b.n[1]; ++j)
      for (int i = 0; i < b.n[0]; ++i) rot.add(b.node(i, j, k), &g.value[b.index(i, j, k)]);
  const Reconstruction a = reconstruct_from_cloud(rot, "rotated", p, ReconstructOptions{});
  EXPECT_EQ(a.samples.method, "scattered_crossing_brent");
  expect_accurate(a, "rotated grid + model");
  // Random samples with g and no model: linear roots between neighbours (g is quadratic along a segment:
  // error ~ (segment length)² / (8 r), biased outward), PCL normals. Stated accuracy: radius 2e-3 rel,
  // axis 0.1°, offset 1e-3 r with 40 000 samples (measured 5.7e-4, 2.6e-3°, 1.6e-5 r).
  std::mt19937 rng(12);
  std::uniform_real_distribution<double> u(0, 1);
  PointCloud sc;
  sc.field_names = {"g"};
  for (int i = 0; i < 40000; ++i) {
    const Vec3 w = b.origin + b.w_R_b * b.extent().cwiseProduct(Vec3(u(rng), u(rng), u(rng)));
    const double v = signed_field(p, w);
    sc.add(w, &v);
  }
  Reconstruction r = reconstruct_from_cloud(sc, "scattered", std::nullopt, ReconstructOptions{});
  EXPECT_EQ(r.samples.method, "scattered_crossing_linear");
  r.analytic = singularity_cylinder(p);
  ASSERT_NE(r.best(), nullptr);
  const CylinderComparison c = compare_cylinders(r.best()->cylinder, *r.analytic, r.box.origin + 0.5 * r.box.extent());
  std::cerr << "scattered g: n " << r.samples.size() << " fit " << r.best()->method << " radius_rel " << c.radius_rel
            << " angle " << c.axis_angle_deg << " offset/r " << c.axis_offset / r.analytic->radius << "\n";
  EXPECT_LE(c.radius_rel, 2e-3);
  EXPECT_LE(c.axis_angle_deg, 0.1);
  EXPECT_LE(c.axis_offset, 1e-3 * r.analytic->radius);
}

}  // namespace
}  // namespace vsing::reconstruct
