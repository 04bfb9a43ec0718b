// The orientation-free signed field g(c) = det(L)·(Z1 Z2 Z3)³ of a camera centre c, computed from the core
// model (observe + interaction_matrix3 + determinant), and its sampling on a box of camera centres.
#pragma once

#include <vector>

#include "vsing/core/cylinder.h"
#include "vsing/core/types.h"

namespace vsing::reconstruct {

/// g(c) = det(L(c, R)) · (Z1 Z2 Z3)³ with R the look-at orientation towards the centroid (rows x1, y1, …).
/// g does not depend on R (det_identity_rhs: g = (2A)²(r² − ρ²)); the look-at is only a concrete choice.
/// Points behind the camera are allowed (g is a polynomial identity in the camera-frame coordinates);
/// returns NaN when a depth vanishes (|Z| <= 1e-12 · scene scale) or c is at the centroid.
/// Precondition: pts.size() == 3.
double signed_field(const Points3& pts, const Vec3& w_c);

/// Central-difference gradient of signed_field with step h (scene units).
Vec3 signed_field_gradient(const Points3& pts, const Vec3& w_c, double h);

/// A box of camera centres: origin + R·(i·step_x, j·step_y, k·step_z), i < n[0], j < n[1], k < n[2];
/// R's columns are the box axes in the world (orthonormal).
struct SweepBox {
  Vec3 origin = Vec3::Zero();
  Mat3 w_R_b = Mat3::Identity();
  Vec3 step = Vec3::Ones();
  Eigen::Vector3i n = Eigen::Vector3i::Constant(2);

  Vec3 node(int i, int j, int k) const { return origin + w_R_b * Vec3(i * step[0], j * step[1], k * step[2]); }
  std::size_t index(int i, int j, int k) const {
    return static_cast<std::size_t>(i) + static_cast<std::size_t>(n[0]) * (j + static_cast<std::size_t>(n[1]) * k);
  }
  std::size_t size() const { return static_cast<std::size_t>(n[0]) * n[1] * n[2]; }
  /// Box corner opposite to origin.
  Vec3 extent() const { return Vec3((n[0] - 1) * step[0], (n[1] - 1) * step[1], (n[2] - 1) * step[2]); }
  /// True when w_p lies in the box (with a relative margin `rel` of the extent).
  bool contains(const Vec3& w_p, double rel = 1e-9) const;
};

/// Frame of the automatic box.
enum class BoxFrame { Plane, World };

/// Options of the automatic box around three points: in-plane half-width `half_width` circumradii around
/// the circumcentre, heights [h_min, h_max] circumradii above the plane (along its unit normal), `cells`
/// grid cells along the longest side. Plane: box axes (e1, e2, n) of the triangle; World: the world-axis
/// box enclosing that region.
struct AutoBoxOptions {
  double half_width = 2.0;
  double h_min = 0.2;
  double h_max = 2.0;
  int cells = 48;
  BoxFrame frame = BoxFrame::Plane;
};

/// The automatic sweep box around three points (GeometryError when they are degenerate).
SweepBox auto_box(const Points3& pts, const AutoBoxOptions& o = {});

/// Values of a field on every node of a box, in SweepBox::index order (NaN where undefined).
struct GridField {
  SweepBox box;
  std::vector<double> value;
};

/// g on every node, in parallel (TBB); same values for any thread count.
GridField sample_signed_field(const Points3& pts, const SweepBox& box);

}  // namespace vsing::reconstruct
