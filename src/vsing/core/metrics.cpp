// Rank, conditioning and FIM metrics of L.
#include "vsing/core/metrics.h"

#include "vsing/core/eigen6.h"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <Eigen/SVD>
#include <cmath>
#include <limits>

namespace vsing {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

void finish(Metrics& m, double rank_rtol) {
  m.rank = 0;
  for (int i = 0; i < 6; ++i)
    if (m.sigma[i] > rank_rtol * m.sigma[0]) ++m.rank;
  m.cond = m.sigma[5] > 0 ? m.sigma[0] / m.sigma[5] : kInf;
}
}  // namespace

Vec6 singular_values6(const Mat6& A, double* det_out) {
  const double det = determinant6(A);
  if (det_out) *det_out = det;
  Mat6 G;
  G.noalias() = A.transpose() * A;
  const Vec6 ev = symmetric_eigenvalues6(G);  // ascending
  Vec6 s;
  for (int i = 0; i < 6; ++i) s[i] = std::sqrt(std::max(ev[5 - i], 0.0));
  const double p5 = s[0] * s[1] * s[2] * s[3] * s[4];
  if (p5 > 0 && std::isfinite(det)) s[5] = std::min(std::abs(det) / p5, s[4]);
  return s;
}

Metrics compute_metrics3(const Mat6& L, const Vec6& s, double rank_rtol) {
  Metrics m;
  m.sigma = singular_values6(L, &m.det_L);
  double prod_s = 1.0;
  bool isotropic = true;
  for (int i = 0; i < 6; ++i) {
    prod_s *= s[i];
    isotropic = isotropic && s[i] == s[0];
  }
  // One log instead of six when the product is a normal number (it is for any sensible noise model).
  double sum_log_s = 0.0;
  if (std::isnormal(prod_s)) {
    sum_log_s = std::log(prod_s);
  } else {
    for (int i = 0; i < 6; ++i) sum_log_s += std::log(s[i]);
  }
  m.trace_F = (L.rowwise().squaredNorm().transpose() * s).value();
  m.det_F = m.det_L * m.det_L * prod_s;
  m.logdet_F = 2.0 * std::log(std::abs(m.det_L)) + sum_log_s;
  if (isotropic) {
    m.lambda_min_F = s[0] * m.sigma[5] * m.sigma[5];
    m.lambda_max_F = s[0] * m.sigma[0] * m.sigma[0];
  } else {
    const Mat6 W = s.cwiseSqrt().asDiagonal() * L;
    const Vec6 sw = singular_values6(W);
    m.lambda_min_F = sw[5] * sw[5];
    m.lambda_max_F = sw[0] * sw[0];
  }
  finish(m, rank_rtol);
  return m;
}

Metrics compute_metrics(const MatX6& L, const VecX& s, double rank_rtol) {
  if (L.rows() == 6) return compute_metrics3(Mat6(L), Vec6(s), rank_rtol);
  Metrics m;
  const int k = std::min<int>(static_cast<int>(L.rows()), 6);
  Eigen::JacobiSVD<MatX6> svd(L);
  m.sigma.setZero();
  m.sigma.head(k) = svd.singularValues().head(k);
  m.det_L = kNaN;
  m.trace_F = (L.rowwise().squaredNorm().transpose() * s).value();
  const MatX6 W = s.cwiseSqrt().asDiagonal() * L;
  Eigen::JacobiSVD<MatX6> svdw(W);
  Vec6 sw = Vec6::Zero();
  sw.head(k) = svdw.singularValues().head(k);
  m.lambda_min_F = sw[5] * sw[5];
  m.lambda_max_F = sw[0] * sw[0];
  double logdet = 0.0;
  for (int i = 0; i < 6; ++i) logdet += 2.0 * std::log(sw[i]);
  m.logdet_F = logdet;
  m.det_F = std::exp(logdet);
  finish(m, rank_rtol);
  return m;
}

}  // namespace vsing
