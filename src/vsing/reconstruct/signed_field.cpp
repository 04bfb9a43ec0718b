// The signed field g = det(L)·(Z1 Z2 Z3)³ from the core model, and its sampling on a box.
#include "vsing/reconstruct/signed_field.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <Eigen/LU>
#include <cmath>
#include <limits>

#include "vsing/core/interaction.h"
#include "vsing/core/pose.h"
#include "vsing/core/projection.h"

namespace vsing::reconstruct {

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
}

double signed_field(const Points3& pts, const Vec3& w_c) {
  const Vec3 centroid = (pts[0] + pts[1] + pts[2]) / 3.0;
  const double scale = std::max({(pts[0] - centroid).norm(), (pts[1] - centroid).norm(), (pts[2] - centroid).norm()});
  if (!((w_c - centroid).norm() > 1e-12 * scale)) return kNaN;
  const Pose w_T_c = look_at(w_c, centroid);
  Features f;
  // z_min = −∞: a point behind the camera still gives the right value (polynomial identity).
  try_observe(w_T_c, pts, f, -std::numeric_limits<double>::infinity());
  for (int i = 0; i < 3; ++i)
    if (!(std::abs(f.Z[i]) > 1e-12 * scale)) return kNaN;
  const Mat6 L = interaction_matrix3(f);
  const double z3 = f.Z[0] * f.Z[1] * f.Z[2];
  return L.partialPivLu().determinant() * z3 * z3 * z3;
}

Vec3 signed_field_gradient(const Points3& pts, const Vec3& w_c, double h) {
  Vec3 g;
  for (int k = 0; k < 3; ++k) {
    Vec3 a = w_c, b = w_c;
    a[k] += h;
    b[k] -= h;
    g[k] = (signed_field(pts, a) - signed_field(pts, b)) / (2 * h);
  }
  return g;
}

bool SweepBox::contains(const Vec3& w_p, double rel) const {
  const Vec3 b = w_R_b.transpose() * (w_p - origin);
  const Vec3 e = extent();
  for (int k = 0; k < 3; ++k)
    if (b[k] < -rel * e[k] || b[k] > e[k] * (1 + rel)) return false;
  return true;
}

SweepBox auto_box(const Points3& pts, const AutoBoxOptions& o) {
  const Cylinder cyl = singularity_cylinder(pts);
  if (!(o.half_width > 0) || !(o.h_max > o.h_min) || o.cells < 2)
    throw Error("auto_box: need half_width > 0, h_max > h_min and cells >= 2");
  const double r = cyl.radius;
  const Vec3 e1 = (pts[0] - cyl.center).normalized();
  const Vec3 e2 = cyl.axis.cross(e1);
  SweepBox box;
  Vec3 lo, hi;
  if (o.frame == BoxFrame::Plane) {
    box.w_R_b.col(0) = e1;
    box.w_R_b.col(1) = e2;
    box.w_R_b.col(2) = cyl.axis;
    lo = Vec3(-o.half_width * r, -o.half_width * r, o.h_min * r);
    hi = Vec3(o.half_width * r, o.half_width * r, o.h_max * r);
    box.origin = cyl.center + box.w_R_b * lo;
  } else {
    // World-axis box enclosing the plane-frame box's eight corners.
    lo = Vec3::Constant(std::numeric_limits<double>::infinity());
    hi = -lo;
    for (int c = 0; c < 8; ++c) {
      const Vec3 b((c & 1 ? 1 : -1) * o.half_width * r, (c & 2 ? 1 : -1) * o.half_width * r,
                   (c & 4 ? o.h_max : o.h_min) * r);
      const Vec3 w = cyl.center + b[0] * e1 + b[1] * e2 + b[2] * cyl.axis;
      lo = lo.cwiseMin(w);
      hi = hi.cwiseMax(w);
    }
    box.origin = lo;
    hi -= lo;
    lo.setZero();
  }
  const Vec3 size = hi - lo;
  const double h = size.maxCoeff() / o.cells;
  for (int k = 0; k < 3; ++k) {
    box.n[k] = std::max(2, static_cast<int>(std::ceil(size[k] / h - 1e-9)) + 1);
    box.step[k] = size[k] / (box.n[k] - 1);
  }
  return box;
}

GridField sample_signed_field(const Points3& pts, const SweepBox& box) {
  if (pts.size() != 3) throw GeometryError("the signed field det(L)·(Z1 Z2 Z3)³ needs exactly three points");
  triangle_geometry(pts[0], pts[1], pts[2]);  // degenerate points: a clear GeometryError
  GridField g;
  g.box = box;
  g.value.assign(box.size(), kNaN);
  tbb::parallel_for(tbb::blocked_range<int>(0, box.n[2]), [&](const tbb::blocked_range<int>& rk) {
    for (int k = rk.begin(); k < rk.end(); ++k)
      for (int j = 0; j < box.n[1]; ++j)
        for (int i = 0; i < box.n[0]; ++i) g.value[box.index(i, j, k)] = signed_field(pts, box.node(i, j, k));
  });
  return g;
}

}  // namespace vsing::reconstruct
