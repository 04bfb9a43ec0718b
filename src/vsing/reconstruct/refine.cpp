// NLopt least-squares polish of the 5 cylinder parameters.
#include "vsing/reconstruct/refine.h"

#include <nlopt.hpp>

#include <chrono>
#include <cmath>

namespace vsing::reconstruct {

CylinderChart CylinderChart::around(const Cylinder& g) {
  CylinderChart c;
  c.a0 = g.axis.normalized();
  c.p0 = g.center;
  const Vec3 t = std::abs(c.a0.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY();
  c.e1 = c.a0.cross(t).normalized();
  c.e2 = c.a0.cross(c.e1);
  c.scale = g.radius > 0 ? g.radius : 1.0;
  return c;
}

Cylinder CylinderChart::cylinder(const double* x) const {
  Cylinder c;
  c.axis = (a0 + x[0] * e1 + x[1] * e2).normalized();
  c.center = p0 + scale * (x[2] * e1 + x[3] * e2);
  c.radius = scale * x[4];
  return c;
}

void CylinderChart::initial(const Cylinder& g, double* x) const {
  const Vec3 a = g.axis.normalized() * (g.axis.dot(a0) < 0 ? -1.0 : 1.0);
  x[0] = a.dot(e1) / a.dot(a0);
  x[1] = a.dot(e2) / a.dot(a0);
  // The point of g's axis in the plane through p0 normal to a0.
  const double s = (p0 - g.center).dot(a0) / a.dot(a0);
  const Vec3 q = g.center + s * a - p0;
  x[2] = q.dot(e1) / scale;
  x[3] = q.dot(e2) / scale;
  x[4] = g.radius / scale;
}

void CylinderChart::residuals(const Points3& pts, const double* x, VecX& r, Eigen::MatrixXd* J) const {
  const Vec3 ah = a0 + x[0] * e1 + x[1] * e2;
  const double na = ah.norm();
  const Vec3 a = ah / na;
  const Vec3 p = p0 / scale + x[2] * e1 + x[3] * e2;  // in scaled units
  const int n = static_cast<int>(pts.size());
  r.resize(n);
  if (J) J->resize(n, 5);
  for (int i = 0; i < n; ++i) {
    const Vec3 w = pts[i] / scale - p;
    const double wa = w.dot(a);
    const Vec3 q = w - wa * a;  // component perpendicular to the axis
    const double rho = q.norm();
    r[i] = rho - x[4];
    if (J) {
      // ∂ρ/∂a = −(w·a) q / ρ (on the tangent of the unit sphere), ∂a/∂â = (I − a aᵀ)/|â|, ∂ρ/∂p = −q/ρ.
      const double ir = rho > 0 ? 1.0 / rho : 0.0;
      const Vec3 da = -wa * ir * (q - a * a.dot(q)) / na;  // a·q = 0 up to rounding
      (*J)(i, 0) = da.dot(e1);
      (*J)(i, 1) = da.dot(e2);
      (*J)(i, 2) = -ir * q.dot(e1);
      (*J)(i, 3) = -ir * q.dot(e2);
      (*J)(i, 4) = -1.0;
    }
  }
}

namespace {
struct Problem {
  const CylinderChart* chart;
  const Points3* pts;
  int evals = 0;
  VecX r;
  Eigen::MatrixXd J;
};

double objective(const std::vector<double>& x, std::vector<double>& grad, void* data) {
  auto* P = static_cast<Problem*>(data);
  ++P->evals;
  const bool want = !grad.empty();
  P->chart->residuals(*P->pts, x.data(), P->r, want ? &P->J : nullptr);
  if (want) {
    const Eigen::VectorXd g = 2.0 * P->J.transpose() * P->r;
    for (int k = 0; k < 5; ++k) grad[k] = g[k];
  }
  return P->r.squaredNorm();
}

std::vector<double> run(nlopt::algorithm alg, Problem& P, const std::vector<double>& x0, const PolishOptions& o) {
  std::vector<double> x = x0;
  nlopt::opt opt(alg, 5);
  opt.set_min_objective(objective, &P);
  opt.set_xtol_rel(o.xtol_rel);
  opt.set_ftol_abs(0);
  opt.set_maxeval(o.max_evaluations);
  double f = 0;
  try {
    opt.optimize(x, f);
  } catch (const nlopt::roundoff_limited&) {
    // the minimum is reached to rounding: x holds the best point
  } catch (const std::runtime_error&) {
    // "nlopt failure" (e.g. SLSQP on a degenerate step): keep the input point of this stage
    return x0;
  }
  return x;
}
}  // namespace

CylinderFit polish_cylinder(const Points3& all, const Cylinder& guess, const PolishOptions& o) {
  const auto t0 = std::chrono::steady_clock::now();
  CylinderFit fit;
  fit.method = "nlopt_polish";
  Cylinder cur = guess;
  Points3 pts;
  double threshold = o.inlier_threshold;
  for (int round = 0; round < std::max(1, o.rounds); ++round) {
    pts.clear();
    for (const Vec3& p : all)
      if (threshold <= 0 || std::abs(cur.signed_distance(p)) <= threshold) pts.push_back(p);
    if (pts.size() < 5) {
      fit.note = "fewer than 5 samples near the guess";
      fit.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      return fit;
    }
    const CylinderChart chart = CylinderChart::around(cur);
    std::vector<double> x(5);
    chart.initial(cur, x.data());
    Problem P{&chart, &pts, 0, {}, {}};
    x = run(nlopt::LD_LBFGS, P, x, o);
    x = run(nlopt::LD_SLSQP, P, x, o);
    fit.evaluations += P.evals;
    cur = chart.cylinder(x.data());
    // Next round: keep the samples within 4 RMS of this fit (never more than the first threshold), so
    // that a few stray samples (σ_min valleys on grazing lines) do not pull the polish.
    if (o.inlier_threshold > 0) {
      double ss = 0;
      for (const Vec3& p : pts) ss += std::pow(cur.signed_distance(p), 2);
      const double rms = std::sqrt(ss / static_cast<double>(pts.size()));
      threshold = std::min(threshold, std::max(4 * rms, 1e-9 * cur.radius));
    }
  }
  fit.found = std::isfinite(cur.radius) && cur.radius > 0;
  fit.cylinder = cur;
  fit.inliers = pts.size();
  double ss = 0;
  for (const Vec3& p : pts) ss += std::pow(cur.signed_distance(p), 2);
  fit.rms = std::sqrt(ss / static_cast<double>(pts.size()));
  fit.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return fit;
}

}  // namespace vsing::reconstruct
