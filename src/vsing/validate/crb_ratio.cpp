// The Satterthwaite–Welch χ² interval of tr(MSE) / tr(F⁻¹) and its verdict (Boost.Math for the χ² quantile).
#include "vsing/validate/crb_ratio.h"

#include <boost/math/distributions/chi_squared.hpp>

#include <Eigen/Eigenvalues>
#include <cassert>
#include <cmath>

namespace vsing::validate {

double chi2_quantile(double p, double dof) {
  assert(p > 0 && p < 1 && dof > 0);
  return boost::math::quantile(boost::math::chi_squared_distribution<double>(dof), p);
}

double effective_dimensions(const Mat6& C) {
  if (!C.allFinite()) return 0;
  const Vec6 lambda = Eigen::SelfAdjointEigenSolver<Mat6>(C, Eigen::EigenvaluesOnly).eigenvalues();
  const double s1 = lambda.sum(), s2 = lambda.squaredNorm();
  if (!(s1 > 0) || !(s2 > 0) || !std::isfinite(s1 * s1 / s2)) return 0;
  return s1 * s1 / s2;
}

CrbRatioInterval crb_ratio_interval(double ratio, long n, double effective_dims, double level) {
  assert(level > 0 && level < 1);
  CrbRatioInterval ci;
  if (n <= 0 || !(effective_dims > 0) || !std::isfinite(ratio) || ratio < 0) return ci;
  ci.dof = static_cast<double>(n) * effective_dims;
  const double alpha = 1 - level;
  // R ν / ρ ~ χ²_ν for the true ratio ρ: the pivot gives the interval of ρ.
  ci.lo = ratio * ci.dof / chi2_quantile(1 - alpha / 2, ci.dof);
  ci.hi = ratio * ci.dof / chi2_quantile(alpha / 2, ci.dof);
  return ci;
}

CrbVerdict crb_verdict(double ratio, const CrbRatioInterval& ci) {
  if (!(ci.dof > 0) || !std::isfinite(ratio)) return CrbVerdict::Undefined;
  if (ci.lo > 1) return CrbVerdict::Above;
  if (ci.hi < 1) return CrbVerdict::Below;
  return CrbVerdict::Consistent;
}

const char* verdict_token(CrbVerdict v) {
  switch (v) {
    case CrbVerdict::Consistent: return "consistent";
    case CrbVerdict::Above: return "above";
    case CrbVerdict::Below: return "below";
    case CrbVerdict::Undefined: break;
  }
  return "undefined";
}

const char* verdict_words(CrbVerdict v) {
  switch (v) {
    case CrbVerdict::Consistent: return "consistent with the bound";
    case CrbVerdict::Above: return "above the bound (the estimator is not efficient here)";
    case CrbVerdict::Below: return "below the bound";
    case CrbVerdict::Undefined: break;
  }
  return "undefined (no estimate near the true pose, or F singular)";
}

}  // namespace vsing::validate
