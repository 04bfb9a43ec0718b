// Samples of the singular surface: zero crossings of a signed field along grid edges (polished by a 1-D
// root solve so they lie on the surface), or, when only σ_min is known, the valleys of σ_min.
#pragma once

#include <functional>
#include <string>

#include "vsing/export/point_cloud.h"
#include "vsing/reconstruct/signed_field.h"

namespace vsing::reconstruct {

struct SingularSamples {
  Points3 points;
  Points3 normals;       ///< unit normals (same size as points), or empty when unknown
  std::string method;    ///< "zero_crossing_brent" / "_cubic", "scattered_crossing_brent" / "_linear",
                         ///< "sigma_min_valley", "sigma_min_threshold"
  std::size_t edges = 0; ///< grid edges (or grid lines) examined
  std::size_t size() const { return points.size(); }
};

using ScalarField = std::function<double(const Vec3&)>;

/// Brent's root of f on [a, b] with f(a)·f(b) <= 0 (fa, fb given); |b − a| shrinks below xtol.
double brent_root(const std::function<double(double)>& f, double a, double b, double fa, double fb, double xtol,
                  int max_iter = 100);

struct CrossingOptions {
  /// Root tolerance along an edge, relative to the edge length.
  double xtol_rel = 1e-12;
  /// Step of the central-difference normal, relative to the smallest grid step.
  double normal_step_rel = 1e-3;
};

/// Zero crossings of `grid` along its edges (sign change between finite node values). With `exact`, each
/// crossing is polished by Brent on exact(p(t)) along the edge and the normal is the central-difference
/// gradient of `exact`; without it, by the root of the cubic through the four grid values on the edge's
/// line (linear at the box border) and the normal from grid differences. Same order for any thread count.
SingularSamples zero_crossings(const GridField& grid, const ScalarField* exact = nullptr, const CrossingOptions& o = {});

/// Valleys of σ_min (≈ c·|distance| near the surface) along grid lines: node i is kept when f(i) is a local
/// minimum and the lines through (i−2, i−1) and (i+1, i+2) meet at t ∈ [i−1, i+1] with a value below
/// `zero_tol` × max(f(i−2), f(i+2)) (a V that reaches zero, not a smooth dip). The five values are then
/// unfolded into a signed function (sign flipped past the crossing, in [i−1, i] or [i, i+1], whichever
/// hypothesis is smoother by the 4th difference) and the sample is the root of the cubic through the four
/// nodes around the crossing; its normal is ∇f(i+1) − ∇f(i−1) (grid differences), normalized.
SingularSamples sigma_min_valleys(const GridField& sigma_min, double zero_tol = 0.1);

/// Samples with σ_min <= threshold (scattered clouds, no grid): the crude fallback; no normals.
SingularSamples sigma_min_threshold(const PointCloud& cloud, int sigma_field, double threshold);

/// Pairs (i, j) among each sample's k nearest neighbours (PCL kd-tree) with v[i] > 0 >= v[j]; NaN values
/// are skipped. Deterministic order (by i, then by neighbour distance).
std::vector<std::pair<int, int>> sign_change_pairs(const Points3& pts, const std::vector<double>& v, int k);

/// Zero crossings of a signed field sampled on a scattered cloud (or a grid in another frame): on the
/// segment of every sign-change pair, Brent on `exact` when given (normals from its gradient), else the
/// linear root (no normals).
SingularSamples scattered_crossings(const Points3& pts, const std::vector<double>& v, const ScalarField* exact,
                                    int k = 8);

/// Recognizes a regular grid in a cloud (unique x, y, z values with a uniform step each, world axes; missing
/// nodes allowed and NaN): the field `field` on it. Throws InputError naming `source` when it is no grid.
GridField grid_from_cloud(const PointCloud& cloud, int field, const std::string& source);

}  // namespace vsing::reconstruct
