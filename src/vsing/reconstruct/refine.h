// Least-squares polish of a cylinder with NLopt: the 5 parameters (axis direction 2, axis point 2 in the
// plane normal to the initial axis, radius), analytic gradient.
#pragma once

#include "vsing/reconstruct/cylinder_fit.h"

namespace vsing::reconstruct {

/// Local parametrization around a guess (p0, a0) with e1, e2 ⟂ a0, coordinates scaled by `scale`:
///   a(x) = normalize(a0 + x0 e1 + x1 e2),  p(x) = p0 + scale (x2 e1 + x3 e2),  R(x) = scale x4.
struct CylinderChart {
  Vec3 p0 = Vec3::Zero(), a0 = Vec3::UnitZ(), e1 = Vec3::UnitX(), e2 = Vec3::UnitY();
  double scale = 1;

  static CylinderChart around(const Cylinder& guess);
  Cylinder cylinder(const double* x) const;
  /// x of `c` itself in this chart is (0, 0, 0, 0, R/scale) when c is the guess.
  void initial(const Cylinder& guess, double* x) const;
  /// Scaled residuals r_i = (ρ_i − R) / scale of the points, and optionally their Jacobian (n × 5).
  void residuals(const Points3& pts, const double* x, VecX& r, Eigen::MatrixXd* J = nullptr) const;
};

struct PolishOptions {
  double inlier_threshold = 0;  ///< samples with |d| <= this to the guess are used (0: all)
  int rounds = 3;               ///< rounds; each next one keeps the samples within 4 RMS of the last fit
  double xtol_rel = 1e-14;
  int max_evaluations = 2000;
};

/// NLopt LD_LBFGS on Σ r_i² (analytic gradient) from `guess`, then LD_SLSQP from there (it lands exactly on
/// the least-squares minimum when LBFGS stalls on a flat objective).
CylinderFit polish_cylinder(const Points3& pts, const Cylinder& guess, const PolishOptions& o = {});

}  // namespace vsing::reconstruct
