// Assembly of the batch information matrix: image blocks and SE(3) motion-prior factors.
#include "vsing/temporal/batch_information.h"

#include <cassert>
#include <cmath>

#include "vsing/core/fisher.h"
#include "vsing/core/interaction.h"
#include "vsing/temporal/se3_jacobians.h"

namespace vsing::temporal {

MotionPrior parse_motion_prior(const std::string& name) {
  if (name == "random_walk") return MotionPrior::RandomWalk;
  if (name == "constant_velocity") return MotionPrior::ConstantVelocity;
  throw Error("unknown motion prior '" + name + "': expected random_walk or constant_velocity");
}

std::string to_string(MotionPrior p) { return p == MotionPrior::RandomWalk ? "random_walk" : "constant_velocity"; }

PriorFactor motion_factor(const std::vector<Pose>& T, const std::vector<double>& t, int f, const PriorOptions& opt,
                          bool with_jacobians) {
  PriorFactor pf;
  pf.first = f;
  pf.count = opt.factor_size();
  Vec6 qdiag;
  qdiag << opt.q_trans, opt.q_trans, opt.q_trans, opt.q_rot, opt.q_rot, opt.q_rot;
  if (opt.kind == MotionPrior::RandomWalk) {
    const double dt = t[f + 1] - t[f];
    pf.r = relative_twist(T[f], T[f + 1], with_jacobians ? &pf.J[0] : nullptr, with_jacobians ? &pf.J[1] : nullptr);
    pf.info = (qdiag * dt).cwiseInverse();
  } else {
    const double dt0 = t[f + 1] - t[f], dt1 = t[f + 2] - t[f + 1];
    Mat6 A0, B0, A1, B1;
    const Vec6 r0 = relative_twist(T[f], T[f + 1], with_jacobians ? &A0 : nullptr, with_jacobians ? &B0 : nullptr);
    const Vec6 r1 = relative_twist(T[f + 1], T[f + 2], with_jacobians ? &A1 : nullptr, with_jacobians ? &B1 : nullptr);
    pf.r = r1 / dt1 - r0 / dt0;
    if (with_jacobians) {
      pf.J[0] = -A0 / dt0;
      pf.J[1] = A1 / dt1 - B0 / dt0;
      pf.J[2] = B1 / dt1;
    }
    pf.info = (qdiag * (0.5 * (dt0 + dt1))).cwiseInverse();
  }
  return pf;
}

BatchInformation build_batch_information(const std::vector<Pose>& T, const std::vector<double>& t,
                                         const Points3& pts, const VecX& s, const PriorOptions& opt, double z_min) {
  assert(T.size() == t.size());
  if (T.size() < 2) throw Error("a trajectory needs at least 2 poses");
  if (!(opt.q_trans > 0 && opt.q_rot > 0 && std::isfinite(opt.q_trans) && std::isfinite(opt.q_rot)))
    throw Error("the process noise must be finite and > 0");
  BatchInformation bi;
  bi.N = static_cast<int>(T.size());
  bi.bandwidth = opt.bandwidth();
  bi.F.assign(bi.N, Mat6::Zero());
  bi.observed.assign(bi.N, 0);
  Features f;
  for (int k = 0; k < bi.N; ++k) {
    if (!try_observe(T[k], pts, f, z_min)) continue;
    bi.observed[k] = 1;
    bi.F[k] = fisher_information(interaction_matrix(f), s);
  }
  const int nf = bi.N - opt.factor_size() + 1;
  bi.priors.reserve(std::max(nf, 0));
  for (int k = 0; k < nf; ++k) bi.priors.push_back(motion_factor(T, t, k, opt));
  return bi;
}

namespace {
// Offset of the entry (row 6i + ri, column 6j + cj), i >= j, within column 6j + cj of the band layout:
// the diagonal block's rows cj..5 first, then 6 rows per lower block.
inline int band_offset(int i, int j, int ri, int cj) { return i == j ? ri - cj : (6 - cj) + 6 * (i - j - 1) + ri; }
}  // namespace

SparseMat assemble_lower(const BatchInformation& bi) {
  const int N = bi.N, b = bi.bandwidth, n = 6 * N;
  SparseMat J(n, n);
  std::vector<int> colptr(n + 1, 0);
  for (int j = 0; j < N; ++j) {
    const int below = std::min(N - 1, j + b) - j;
    for (int c = 0; c < 6; ++c) colptr[6 * j + c + 1] = colptr[6 * j + c] + (6 - c) + 6 * below;
  }
  J.resizeNonZeros(colptr[n]);
  std::copy(colptr.begin(), colptr.end(), J.outerIndexPtr());
  int* rows = J.innerIndexPtr();
  double* val = J.valuePtr();
  for (int j = 0; j < N; ++j) {
    const int last = std::min(N - 1, j + b);
    for (int c = 0; c < 6; ++c) {
      int p = colptr[6 * j + c];
      for (int r = c; r < 6; ++r) rows[p++] = 6 * j + r;
      for (int i = j + 1; i <= last; ++i)
        for (int r = 0; r < 6; ++r) rows[p++] = 6 * i + r;
    }
  }
  std::fill(val, val + colptr[n], 0.0);
  auto add_block = [&](int i, int j, const Mat6& B) {  // i >= j; only the lower part of a diagonal block
    for (int c = 0; c < 6; ++c) {
      double* col = val + colptr[6 * j + c];
      for (int r = (i == j ? c : 0); r < 6; ++r) col[band_offset(i, j, r, c)] += B(r, c);
    }
  };
  for (int k = 0; k < N; ++k) add_block(k, k, bi.F[k]);
  for (const auto& pf : bi.priors) {
    for (int a = 0; a < pf.count; ++a) {
      const Mat6 WJa = pf.info.asDiagonal() * pf.J[a];
      for (int c = 0; c <= a; ++c) add_block(pf.first + a, pf.first + c, WJa.transpose() * pf.J[c]);
    }
  }
  return J;
}

Mat6 information_block(const BatchInformation& bi, int i, int j) {
  Mat6 B = Mat6::Zero();
  if (i == j) B = bi.F[i];
  if (std::abs(i - j) > bi.bandwidth) return B;
  const int nf = static_cast<int>(bi.priors.size());
  for (int f = std::max(0, std::max(i, j) - bi.bandwidth); f <= std::min(std::min(i, j), nf - 1); ++f) {
    const PriorFactor& pf = bi.priors[f];
    const int a = i - pf.first, c = j - pf.first;
    if (a < 0 || c < 0 || a >= pf.count || c >= pf.count) continue;
    B += pf.J[a].transpose() * pf.info.asDiagonal() * pf.J[c];
  }
  return B;
}

}  // namespace vsing::temporal
