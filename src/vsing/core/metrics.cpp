// Rank, conditioning and FIM metrics of L.
#include "vsing/core/metrics.h"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <Eigen/QR>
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

// What the noise model contributes to every pose: ∏ s_i, Σ log s_i, and whether S is a multiple of I.
struct Noise {
  double prod = 1.0, sum_log = 0.0;
  bool isotropic = true;
  Vec6 sqrt_s;
  explicit Noise(const Vec6& s) {
    for (int i = 0; i < 6; ++i) {
      prod *= s[i];
      isotropic = isotropic && s[i] == s[0];
      sqrt_s[i] = std::sqrt(s[i]);
    }
    // One log instead of six when the product is a normal number (it is for any sensible noise model).
    if (std::isnormal(prod)) {
      sum_log = std::log(prod);
    } else {
      for (int i = 0; i < 6; ++i) sum_log += std::log(s[i]);
    }
  }
};

// Everything after the singular values and trace F, for one matrix. sw0 and sw5: σ_max and σ_min of
// S^½ L, read only when S is not isotropic. The one-matrix and batched paths both end here, and both form
// trace F = Σ_r s_r Σ_c L_rc² in this order, so they agree bit for bit.
void finish_square(Metrics& m, double trace, const Vec6& s, const Noise& noise, double sw0, double sw5,
                   double rank_rtol) {
  m.trace_F = trace;
  m.det_F = m.det_L * m.det_L * noise.prod;
  m.logdet_F = 2.0 * std::log(std::abs(m.det_L)) + noise.sum_log;
  if (noise.isotropic) {
    m.lambda_min_F = s[0] * m.sigma[5] * m.sigma[5];
    m.lambda_max_F = s[0] * m.sigma[0] * m.sigma[0];
  } else {
    m.lambda_min_F = sw5 * sw5;
    m.lambda_max_F = sw0 * sw0;
  }
  finish(m, rank_rtol);
}
}  // namespace

Metrics compute_metrics3(const Mat6& L, const Vec6& s, double rank_rtol) {
  Metrics m;
  m.sigma = singular_values6(L, &m.det_L);
  const Noise noise(s);
  double sw0 = 0, sw5 = 0;
  if (!noise.isotropic) {
    Mat6 W;
    for (int r = 0; r < 6; ++r)
      for (int c = 0; c < 6; ++c) W(r, c) = noise.sqrt_s[r] * L(r, c);
    const Vec6 sw = singular_values6(W);
    sw0 = sw[0], sw5 = sw[5];
  }
  double trace = 0.0;
  for (int r = 0; r < 6; ++r) {
    double row = 0.0;
    for (int c = 0; c < 6; ++c) row += L(r, c) * L(r, c);
    trace += s[r] * row;
  }
  finish_square(m, trace, s, noise, sw0, sw5, rank_rtol);
  return m;
}

void compute_metrics3(const Batch6& L, const Vec6& s, double rank_rtol, Metrics (&out)[kLanes6], int lanes) {
  Batch6Vec sigma, sigma_w;
  double det[kLanes6], det_w[kLanes6];
  singular_values6(L, sigma, det);
  const Noise noise(s);
  if (!noise.isotropic) {
    Batch6 W;
    for (int r = 0; r < 6; ++r)
      for (int c = 0; c < 6; ++c)
        for (int k = 0; k < kLanes6; ++k) W.a[r][c][k] = noise.sqrt_s[r] * L.a[r][c][k];
    singular_values6(W, sigma_w, det_w);
  } else {
    for (int k = 0; k < kLanes6; ++k) sigma_w.v[0][k] = sigma_w.v[5][k] = 0.0;
  }
  // trace F in loops over the lanes (which vectorise): per lane the same operations in the same order.
  alignas(64) double trace[kLanes6], row[kLanes6];
  for (int k = 0; k < kLanes6; ++k) trace[k] = 0.0;
  for (int r = 0; r < 6; ++r) {
    for (int k = 0; k < kLanes6; ++k) row[k] = 0.0;
    for (int c = 0; c < 6; ++c)
      for (int k = 0; k < kLanes6; ++k) row[k] += L.a[r][c][k] * L.a[r][c][k];
    for (int k = 0; k < kLanes6; ++k) trace[k] += s[r] * row[k];
  }
  for (int k = 0; k < lanes; ++k) {
    Metrics& m = out[k];
    for (int i = 0; i < 6; ++i) m.sigma[i] = sigma.v[i][k];
    m.det_L = det[k];
    finish_square(m, trace[k], s, noise, sigma_w.v[0][k], sigma_w.v[5][k], rank_rtol);
  }
}

Metrics compute_metrics(const MatX6& L, const VecX& s, double rank_rtol) {
  if (L.rows() == 6) return compute_metrics3(Mat6(L), Vec6(s), rank_rtol);
  Metrics m;
  const int k = std::min<int>(static_cast<int>(L.rows()), 6);
  m.sigma.setZero();
  if (L.rows() > 6) {
    // Tall L (n >= 4): σ(L) = σ(R) for L = QR (Householder, backward stable: the same ε‖L‖ accuracy as an SVD
    // of L), and R is 6 × 6: the square kernel (eigen6.h) instead of a dynamic-size Jacobi SVD.
    Mat6 R;
    if (L.rows() <= 32) {  // up to 16 points (the servo's limit): on the stack, no allocation per pose
      using Tall = Eigen::Matrix<double, Eigen::Dynamic, 6, 0, 32, 6>;
      const Eigen::HouseholderQR<Tall> qr{Tall(L)};
      R = qr.matrixQR().topRows<6>().triangularView<Eigen::Upper>();
    } else {
      const Eigen::HouseholderQR<MatX6> qr(L);
      R = qr.matrixQR().topRows<6>().triangularView<Eigen::Upper>();
    }
    m.sigma = singular_values6(R);
  } else {
    Eigen::JacobiSVD<MatX6> svd(L);
    m.sigma.head(k) = svd.singularValues().head(k);
  }
  m.det_L = kNaN;
  m.trace_F = (L.rowwise().squaredNorm().transpose() * s).value();
  Vec6 sw = Vec6::Zero();
  if (s.size() > 0 && (s.array() == s[0]).all() && s[0] > 0) {
    // S = s0 I (the usual uniform image noise): the singular values of √S L are √s0 σ(L), no second SVD.
    sw = std::sqrt(s[0]) * m.sigma;
  } else {
    const MatX6 W = s.cwiseSqrt().asDiagonal() * L;
    Eigen::JacobiSVD<MatX6> svdw(W);
    sw.head(k) = svdw.singularValues().head(k);
  }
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
