// Forward block elimination over a sliding frontier of poses.
#include "vsing/temporal/causal.h"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <limits>

namespace vsing::temporal {

Mat6 infinite_covariance() { return Mat6::Constant(std::numeric_limits<double>::infinity()); }
bool is_infinite(const Mat6& C) { return !std::isfinite(C(0, 0)); }

namespace {

using MatX = Eigen::MatrixXd;

// Inverse of a symmetric 6×6 information, or infinite_covariance() when it is (numerically) singular.
Mat6 covariance_of(const Mat6& S, double rcond) {
  Eigen::SelfAdjointEigenSolver<Mat6> es(S);
  const Vec6 lam = es.eigenvalues();
  if (!(lam[0] > rcond * std::max(lam[5], 0.0))) return infinite_covariance();
  return es.eigenvectors() * lam.cwiseInverse().asDiagonal() * es.eigenvectors().transpose();
}

// Forward elimination over poses [start, end]: frontier Λ over the last (up to b) poses; `visit(k, S_k)`
// receives the Schur complement of the frontier information onto x_k after step k has been added.
template <class Visit>
void forward_eliminate(const BatchInformation& bi, int start, int end, Visit&& visit) {
  const int b = bi.bandwidth;
  MatX Lam(0, 0);
  int lo = start;  // first pose of the frontier
  for (int k = start; k <= end; ++k) {
    const int m = k - lo;  // poses already in the frontier
    MatX G = MatX::Zero(6 * (m + 1), 6 * (m + 1));
    G.topLeftCorner(6 * m, 6 * m) = Lam;
    G.block<6, 6>(6 * m, 6 * m) += bi.F[k];
    // Motion factors that end at k and start inside the window.
    const int f = k - b;
    if (f >= start && f < static_cast<int>(bi.priors.size())) {
      const PriorFactor& pf = bi.priors[f];
      for (int a = 0; a < pf.count; ++a)
        for (int c = 0; c < pf.count; ++c)
          G.block<6, 6>(6 * (pf.first + a - lo), 6 * (pf.first + c - lo)) +=
              pf.J[a].transpose() * pf.info.asDiagonal() * pf.J[c];
    }
    // Schur complement onto x_k.
    Mat6 S = G.bottomRightCorner<6, 6>();
    if (m > 0) {
      Eigen::LDLT<MatX> oo(G.topLeftCorner(6 * m, 6 * m));
      S -= G.bottomLeftCorner(6, 6 * m) * oo.solve(G.topRightCorner(6 * m, 6));
    }
    visit(k, S);
    // Keep the last b poses: eliminate the oldest when the frontier would exceed b.
    if (m + 1 > b) {
      const MatX Goo = G.topLeftCorner<6, 6>();
      const MatX Gor = G.topRightCorner(6, 6 * m);
      Eigen::LDLT<MatX> oo(Goo);
      Lam = G.bottomRightCorner(6 * m, 6 * m) - Gor.transpose() * oo.solve(Gor);
      ++lo;
    } else {
      Lam = G;
    }
  }
}

}  // namespace

std::vector<Mat6> filter_marginals(const BatchInformation& bi, double rcond) {
  std::vector<Mat6> out(bi.N);
  forward_eliminate(bi, 0, bi.N - 1, [&](int k, const Mat6& S) { out[k] = covariance_of(S, rcond); });
  return out;
}

std::vector<Mat6> window_marginals(const BatchInformation& bi, int window, double rcond) {
  if (window < 1) throw Error("the window must hold at least 1 step");
  std::vector<Mat6> out(bi.N);
  for (int k = 0; k < bi.N; ++k) {
    forward_eliminate(bi, std::max(0, k - window + 1), k, [&](int kk, const Mat6& S) {
      if (kk == k) out[k] = covariance_of(S, rcond);
    });
  }
  return out;
}

}  // namespace vsing::temporal
