// Tests of vsing/core/eigen6 and the singular values built on it: Eigen's JacobiSVD for the σ's (1e-9
// relative away from the cylinder, issue #3's accuracy bar), Eigen's SelfAdjointEigenSolver and LU for the
// eigenvalues and the determinant, σ_min linear in the distance to the cylinder; and the batched kernels,
// which must equal the one-matrix kernels bit for bit, lane by lane, on every instruction set the CPU has.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <Eigen/SVD>
#include <algorithm>
#include <cstring>
#include <numeric>
#include <random>
#include <vector>

#include "support/random_scene.h"
#include "vsing/core/interaction.h"
#include "vsing/core/eigen6.h"
#include "vsing/core/metrics.h"

namespace vsing {
namespace {

TEST(Eigen6, SymmetricEigenvaluesAndDeterminantMatchEigen) {
  std::mt19937 rng(11);
  std::normal_distribution<double> g;
  for (int t = 0; t < 500; ++t) {
    Mat6 B;
    for (int i = 0; i < 36; ++i) B.data()[i] = g(rng);
    const Mat6 S = B + B.transpose();
    const Vec6 ref = Eigen::SelfAdjointEigenSolver<Mat6>(S, Eigen::EigenvaluesOnly).eigenvalues();
    const Vec6 got = symmetric_eigenvalues6(S);
    // Backward-stable solvers: absolute agreement to a few ε‖S‖.
    const double scale = ref.cwiseAbs().maxCoeff();
    for (int i = 0; i < 6; ++i) EXPECT_NEAR(got[i], ref[i], 64 * 2.2e-16 * scale) << t;
    const double dref = B.partialPivLu().determinant();
    EXPECT_NEAR(determinant6(B), dref, 1e-12 * std::abs(dref) + 1e-14) << t;
  }
  // Repeated and zero eigenvalues (identity, rank one).
  const Vec6 id = symmetric_eigenvalues6(Mat6::Identity() * 3.0);
  for (int i = 0; i < 6; ++i) EXPECT_DOUBLE_EQ(id[i], 3.0);
  Vec6 u = Vec6::LinSpaced(1.0, 6.0);
  const Vec6 r1 = symmetric_eigenvalues6(u * u.transpose());
  EXPECT_NEAR(r1[5], u.squaredNorm(), 1e-13 * u.squaredNorm());
  for (int i = 0; i < 5; ++i) EXPECT_NEAR(r1[i], 0.0, 1e-13 * u.squaredNorm());
}

TEST(Eigen6, SingularValuesWithin1e9OfJacobiSvdAwayFromTheCylinder) {
  std::mt19937 rng(5);
  int checked = 0;
  double worst = 0;
  for (int t = 0; t < 3000; ++t) {
    const Points3 pts = test::random_triangle(rng);
    const Pose p = test::random_view(rng, pts);
    const Cylinder cyl = singularity_cylinder(pts);
    if (std::abs(cyl.signed_distance(p.w_c)) < 0.05 * cyl.radius) continue;  // "away from the cylinder"
    const Mat6 L = interaction_matrix3(observe(p, pts));
    const Vec6 ref = Eigen::JacobiSVD<Mat6>(L).singularValues();
    double det = 0;
    const Vec6 got = singular_values6(L, &det);
    for (int i = 0; i < 6; ++i) {
      const double rel = std::abs(got[i] - ref[i]) / ref[i];
      worst = std::max(worst, rel);
      EXPECT_LT(rel, 1e-9) << "trial " << t << " sigma_" << i + 1 << " cond " << ref[0] / ref[5];
    }
    EXPECT_NEAR(det, L.partialPivLu().determinant(), 1e-11 * std::abs(det));
    ++checked;
  }
  EXPECT_GT(checked, 2000);
  RecordProperty("worst_relative_error", std::to_string(worst));
}

TEST(Eigen6, OnTheCylinderSigmaMinFollowsTheDistance) {
  // σ_min is linear in the distance d to the cylinder (domain notes: log-log slope 1): from d = 1e-4 to
  // 1e-6 (two decades) σ_min must drop two decades, which the det-based σ_6 resolves and a Gram eigenvalue
  // alone (relative accuracy ε cond²) would not.
  const Points3 pts = {Vec3(0.1, 0, 0), Vec3(-0.05, 0.08, 0), Vec3(-0.07, -0.06, 0)};
  const Vec3 centroid = (pts[0] + pts[1] + pts[2]) / 3.0;
  auto smin = [&](double d) {
    const Pose p = look_at(test::centre_at_distance(pts, d, 0.5, 0.7), centroid);
    return singular_values6(interaction_matrix3(observe(p, pts)))[5];
  };
  const double slope = std::log10(smin(1e-4) / smin(1e-6)) / 2.0;
  EXPECT_NEAR(slope, 1.0, 1e-3);
}

// Graded and clustered spectra, which the root-free QL and the 2×2 closed form must resolve like Eigen's
// solver: Q diag(λ) Qᵀ with λ over 40 decades, with pairs 1e-12 apart, and block-diagonal matrices that
// split into 2×2 blocks at once.
TEST(Eigen6, GradedClusteredAndSplitSpectra) {
  std::mt19937 rng(3);
  std::normal_distribution<double> g;
  auto random_q = [&] {
    Mat6 B;
    for (int i = 0; i < 36; ++i) B.data()[i] = g(rng);
    return Mat6(Eigen::HouseholderQR<Mat6>(B).householderQ());
  };
  const Vec6 spectra[] = {
      (Vec6() << 1e8, 1e4, 1.0, 1e-4, 1e-16, 1e-32).finished(),
      (Vec6() << 2.0, 2.0 + 1e-12, 1.0, 1.0 + 1e-12, -1.0, -1.0 - 1e-12).finished(),
      (Vec6() << 5.0, 5.0, 5.0, 1.0, 1.0, 0.0).finished(),
      (Vec6() << -3.0, 7.0, 1e-300 * 0.0, 2.5, -2.5, 1e3).finished(),
  };
  for (const Vec6& lam : spectra)
    for (int t = 0; t < 50; ++t) {
      const Mat6 Q = random_q();
      const Mat6 A = Q * lam.asDiagonal() * Q.transpose();
      const Mat6 S = 0.5 * (A + A.transpose());
      const Vec6 ref = Eigen::SelfAdjointEigenSolver<Mat6>(S, Eigen::EigenvaluesOnly).eigenvalues();
      const Vec6 got = symmetric_eigenvalues6(S);
      const double scale = ref.cwiseAbs().maxCoeff();
      for (int i = 0; i < 6; ++i) EXPECT_NEAR(got[i], ref[i], 64 * 2.2e-16 * scale) << lam.transpose() << " trial " << t;
    }
  // Scale: the root-free QL squares the off-diagonals, so it is specified for entries within 1e±100
  // (eigen6.h); at 1e±60 it must agree with Eigen to the same relative bound.
  for (double scale : {1e60, 1e-60})
    for (int t = 0; t < 50; ++t) {
      Mat6 B;
      for (int i = 0; i < 36; ++i) B.data()[i] = g(rng);
      const Mat6 S = scale * (B + B.transpose());
      const Vec6 ref = Eigen::SelfAdjointEigenSolver<Mat6>(S, Eigen::EigenvaluesOnly).eigenvalues();
      const Vec6 got = symmetric_eigenvalues6(S);
      const double big = ref.cwiseAbs().maxCoeff();
      for (int i = 0; i < 6; ++i) EXPECT_NEAR(got[i], ref[i], 64 * 2.2e-16 * big) << scale << " trial " << t;
    }
  // Three 2×2 blocks (the closed form runs on each) and a 2×2 block beside a 4×4 one.
  Mat6 blocks = Mat6::Zero();
  blocks.block<2, 2>(0, 0) << 4, 1, 1, 3;
  blocks.block<2, 2>(2, 2) << -2, 0.5, 0.5, -2;
  blocks.block<2, 2>(4, 4) << 1e-8, 3e-9, 3e-9, 2e-8;
  const Vec6 ref = Eigen::SelfAdjointEigenSolver<Mat6>(blocks, Eigen::EigenvaluesOnly).eigenvalues();
  const Vec6 got = symmetric_eigenvalues6(blocks);
  for (int i = 0; i < 6; ++i) EXPECT_NEAR(got[i], ref[i], 16 * 2.2e-16 * 5.0) << i;
  // The 2×2 closed form keeps the small eigenvalue of a nearly singular block relatively accurate:
  // [[1, 1], [1, 1 + 1e-10]] has eigenvalues 2 + 5e-11 and 5e-11·(1 − 2.5e-11) (its determinant over the
  // large one), to which the result agrees to 1e-6 relative where a difference of the two large numbers
  // would keep no digit.
  Mat6 near = Mat6::Identity() * 7.0;
  near.block<2, 2>(4, 4) << 1.0, 1.0, 1.0, 1.0 + 1e-10;
  const Vec6 ev = symmetric_eigenvalues6(near);
  EXPECT_NEAR(ev[0], 1e-10 / (2.0 + 1e-10), 1e-6 * 5e-11);
}

// A sorting network must order any input: every permutation of six distinct values on a diagonal.
TEST(Eigen6, EigenvaluesComeSortedForEveryPermutation) {
  std::array<int, 6> perm = {0, 1, 2, 3, 4, 5};
  const double values[6] = {-2.5, -1.0, 0.0, 0.5, 3.0, 9.0};
  int n = 0;
  do {
    Mat6 D = Mat6::Zero();
    for (int i = 0; i < 6; ++i) D(i, i) = values[perm[static_cast<std::size_t>(i)]];
    const Vec6 ev = symmetric_eigenvalues6(D);
    for (int i = 0; i < 6; ++i) ASSERT_EQ(ev[i], values[i]) << "permutation " << n;
    ++n;
  } while (std::next_permutation(perm.begin(), perm.end()));
  EXPECT_EQ(n, 720);
}

// The kernel tables this CPU can run (the dispatcher's choice is one of them).
std::vector<const detail::Eigen6Kernels*> runnable_kernels() {
  std::vector<const detail::Eigen6Kernels*> k = {&detail::kEigen6Generic};
#if defined(__x86_64__)
  __builtin_cpu_init();
  if (__builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma") && __builtin_cpu_supports("bmi2"))
    k.push_back(&detail::kEigen6Avx2);
  if (__builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512dq") && __builtin_cpu_supports("avx512bw") &&
      __builtin_cpu_supports("avx512vl"))
    k.push_back(&detail::kEigen6Avx512);
#endif
  return k;
}

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// Every lane of every batch equals the one-matrix kernels bit for bit, on every instruction set: L's from
// ordinary views, views on and next to the cylinder, and hard cases (zero, identity, rank one, a zero row
// left of the diagonal, huge and tiny scales) mixed in the same batches.
TEST(Eigen6, BatchedKernelsEqualTheOneMatrixKernelsBitForBit) {
  std::mt19937 rng(17);
  std::normal_distribution<double> g;
  std::vector<Mat6, Eigen::aligned_allocator<Mat6>> mats;
  for (int t = 0; t < 40 * kLanes6; ++t) {
    const Points3 pts = test::random_triangle(rng);
    const int kind = t % 5;
    Pose p;
    if (kind < 3) {
      p = test::random_view(rng, pts);
    } else {
      const double d = kind == 3 ? 0.0 : std::pow(10.0, -3.0 - 6.0 * std::uniform_real_distribution<double>(0, 1)(rng));
      const Vec3 centroid = (pts[0] + pts[1] + pts[2]) / 3.0;
      p = look_at(test::centre_at_distance(pts, d, 0.4, 2 * M_PI * std::uniform_real_distribution<double>(0, 1)(rng)), centroid);
    }
    Features f;
    if (!try_observe(p, pts, f)) continue;
    mats.push_back(interaction_matrix3(f));
  }
  Vec6 u = Vec6::LinSpaced(1.0, 6.0);
  Mat6 zero_row = Mat6::Identity();
  zero_row(3, 3) = 0.0;
  Mat6 big, tiny;
  for (int i = 0; i < 36; ++i) big.data()[i] = 1e60 * g(rng), tiny.data()[i] = 1e-60 * g(rng);
  const Mat6 hard[] = {Mat6::Zero(), Mat6::Identity(), Mat6(u * u.transpose()), zero_row, big, tiny};
  for (std::size_t i = 0; i < std::size(hard); ++i) mats.insert(mats.begin() + static_cast<long>(3 + 7 * i), hard[i]);
  while (mats.size() % kLanes6) mats.push_back(Mat6::Identity());
  const auto kernels = runnable_kernels();
  RecordProperty("instruction_sets", static_cast<int>(kernels.size()));
  for (const auto* k : kernels) {
    SCOPED_TRACE(k->isa);
    for (std::size_t b = 0; b < mats.size(); b += kLanes6) {
      Batch6 L, G;
      for (int j = 0; j < kLanes6; ++j) {
        const Mat6& A = mats[b + static_cast<std::size_t>(j)];
        L.set(j, A);
        G.set(j, A.transpose() * A);
      }
      double ev[6][kLanes6], det[kLanes6], sig[6][kLanes6], sdet[kLanes6];
      k->eigenvalues(G.a, ev);
      k->determinant(L.a, det);
      k->singular_values(L.a, sig, sdet);
      for (int j = 0; j < kLanes6; ++j) {
        const Mat6& A = mats[b + static_cast<std::size_t>(j)];
        const Vec6 ev1 = symmetric_eigenvalues6(Mat6(A.transpose() * A));
        double det1 = 0;
        const Vec6 sig1 = singular_values6(A, &det1);
        EXPECT_TRUE(same_bits(det[j], determinant6(A))) << b + j;
        EXPECT_TRUE(same_bits(sdet[j], det1)) << b + j;
        for (int i = 0; i < 6; ++i) {
          EXPECT_TRUE(same_bits(ev[i][j], ev1[i])) << b + j << " eigenvalue " << i << ": " << ev[i][j] << " vs " << ev1[i];
          EXPECT_TRUE(same_bits(sig[i][j], sig1[i])) << b + j << " sigma " << i << ": " << sig[i][j] << " vs " << sig1[i];
        }
      }
    }
  }
}

// A lane's result does not depend on its neighbours: one matrix put in every lane position among NaN and
// random neighbours gives the same bits, and a NaN lane stays NaN without looping for ever.
TEST(Eigen6, LanesAreIndependent) {
  std::mt19937 rng(23);
  const Points3 pts = test::random_triangle(rng);
  const Mat6 A = interaction_matrix3(observe(test::random_view(rng, pts), pts));
  double det1 = 0;
  const Vec6 sig1 = singular_values6(A, &det1);
  Mat6 nan = Mat6::Constant(std::numeric_limits<double>::quiet_NaN());
  for (const auto* k : runnable_kernels())
    for (int pos = 0; pos < kLanes6; ++pos) {
      Batch6 L;
      for (int j = 0; j < kLanes6; ++j) {
        Mat6 other = interaction_matrix3(observe(test::random_view(rng, pts), pts));
        L.set(j, j == pos ? A : (j % 3 == 0 ? nan : other));
      }
      double sig[6][kLanes6], det[kLanes6];
      k->singular_values(L.a, sig, det);
      for (int i = 0; i < 6; ++i) EXPECT_TRUE(same_bits(sig[i][pos], sig1[i])) << k->isa << " lane " << pos;
      EXPECT_TRUE(same_bits(det[pos], det1)) << k->isa << " lane " << pos;
      const int nan_lane = pos == 0 ? 3 : 0;
      EXPECT_TRUE(std::isnan(sig[0][nan_lane])) << k->isa;
    }
  // The public batched entry points go through the dispatcher, whose choice is reported.
  const std::string isa = eigen6_isa();
  EXPECT_TRUE(isa == "avx512" || isa == "avx2" || isa == "generic") << isa;
}

}  // namespace
}  // namespace vsing
