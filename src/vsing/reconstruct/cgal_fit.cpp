// Everything CGAL in one translation unit (CGAL costs ~13 s and 1 GB to compile): Efficient_RANSAC with
// the Cylinder shape, and the Surface_mesh writer of the fitted cylinder.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Random.h>
#include <CGAL/Shape_detection/Efficient_RANSAC.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh/IO/OFF.h>
#include <CGAL/Surface_mesh/IO/PLY.h>
#include <CGAL/property_map.h>

#include <chrono>
#include <cmath>

#include "vsing/io/atomic_file.h"
#include "vsing/reconstruct/cylinder_fit.h"

namespace vsing::reconstruct {

namespace {
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using Vector = Kernel::Vector_3;
using Pwn = std::pair<Point, Vector>;
using PwnVector = std::vector<Pwn>;
using Traits = CGAL::Shape_detection::Efficient_RANSAC_traits<Kernel, PwnVector, CGAL::First_of_pair_property_map<Pwn>,
                                                             CGAL::Second_of_pair_property_map<Pwn>>;
using Ransac = CGAL::Shape_detection::Efficient_RANSAC<Traits>;
using CgalCylinder = CGAL::Shape_detection::Cylinder<Traits>;
}  // namespace

CylinderFit fit_cgal_ransac(const SingularSamples& s, const RansacOptions& o) {
  const auto t0 = std::chrono::steady_clock::now();
  CylinderFit fit;
  fit.method = "cgal_efficient_ransac";
  if (s.normals.size() != s.points.size()) {
    fit.note = "no normals";
    return fit;
  }
  PwnVector pts;
  pts.reserve(s.size());
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s.normals[i].squaredNorm() == 0) continue;
    pts.emplace_back(Point(s.points[i].x(), s.points[i].y(), s.points[i].z()),
                     Vector(s.normals[i].x(), s.normals[i].y(), s.normals[i].z()));
  }
  if (pts.size() < 10) {
    fit.note = "fewer than 10 samples with normals";
    return fit;
  }
  CGAL::get_default_random() = CGAL::Random(o.seed);  // Efficient_RANSAC draws from the default random
  Ransac ransac;
  ransac.set_input(pts);
  ransac.add_shape_factory<CgalCylinder>();
  Ransac::Parameters p;
  p.probability = o.probability;
  p.min_points = o.min_points ? o.min_points : std::max<std::size_t>(10, pts.size() / 10);
  p.epsilon = o.epsilon;
  p.cluster_epsilon = o.cluster_epsilon;
  p.normal_threshold = std::cos(o.normal_threshold_deg * M_PI / 180.0);
  ransac.detect(p);
  std::size_t best = 0;
  for (const auto& shape : ransac.shapes()) {
    const auto* c = dynamic_cast<const CgalCylinder*>(shape.get());
    if (!c) continue;
    ++fit.shapes;
    const std::size_t n = shape->indices_of_assigned_points().size();
    if (n <= best) continue;
    best = n;
    const auto line = c->axis();
    const Point a = line.point(0);
    Vec3 dir(line.to_vector().x(), line.to_vector().y(), line.to_vector().z());
    fit.cylinder.center = Vec3(a.x(), a.y(), a.z());
    fit.cylinder.axis = dir.normalized();
    fit.cylinder.radius = c->radius();
    fit.inliers = n;
    double ss = 0;
    for (std::size_t idx : shape->indices_of_assigned_points()) {
      const Point& q = pts[idx].first;
      const double d = fit.cylinder.signed_distance(Vec3(q.x(), q.y(), q.z()));
      ss += d * d;
    }
    fit.rms = std::sqrt(ss / static_cast<double>(n));
    fit.found = true;
  }
  if (!fit.found) fit.note = "Efficient_RANSAC detected no cylinder";
  fit.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return fit;
}

void write_mesh_ply_off(const TriangleMesh& m, const std::filesystem::path& ply, const std::filesystem::path& off) {
  using Mesh = CGAL::Surface_mesh<Point>;
  Mesh sm;
  std::vector<Mesh::Vertex_index> vi;
  vi.reserve(m.vertices.size());
  for (const Vec3& v : m.vertices) vi.push_back(sm.add_vertex(Point(v.x(), v.y(), v.z())));
  for (const auto& f : m.faces)
    if (sm.add_face(vi[f[0]], vi[f[1]], vi[f[2]]) == Mesh::null_face())
      throw Error("cylinder mesh: a face could not be added (non-manifold triangulation)");
  {
    AtomicFile f(ply);
    f.stream().precision(17);
    if (!CGAL::IO::write_PLY(f.stream(), sm)) throw Error("CGAL could not write '" + ply.string() + "'");
    f.commit();
  }
  {
    AtomicFile f(off);
    f.stream().precision(17);
    if (!CGAL::IO::write_OFF(f.stream(), sm)) throw Error("CGAL could not write '" + off.string() + "'");
    f.commit();
  }
}

}  // namespace vsing::reconstruct
