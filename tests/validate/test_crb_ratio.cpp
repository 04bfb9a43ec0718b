// Tests of vsing/validate/crb_ratio: the χ² quantile against published table values, the effective number of
// dimensions by hand, the interval and its verdicts, and the coverage of the 95 % interval measured on
// synthetic experiments drawn from the exact Gaussian (its own generator, not vsing's).
#include "vsing/validate/crb_ratio.h"

#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <Eigen/QR>
#include <cmath>
#include <cstdio>
#include <limits>
#include <random>

using namespace vsing;
using namespace vsing::validate;

namespace {
// A covariance with eigenvalues `lambda` in a random orthonormal basis.
Mat6 rotated_covariance(const Vec6& lambda, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> g;
  Mat6 A;
  for (int i = 0; i < 36; ++i) A(i / 6, i % 6) = g(rng);
  const Mat6 Q = Eigen::HouseholderQR<Mat6>(A).householderQ();
  return Q * lambda.asDiagonal() * Q.transpose();
}

struct Coverage {
  double inside = 0, above = 0, below = 0;  // fractions of the experiments by verdict
};

// `experiments` Monte Carlo experiments of n errors e_i = chol(C) z_i, z_i ~ N(0, I) (std::mt19937_64 and
// std::normal_distribution): the exact Gaussian of an efficient estimator with covariance scale·C. Each
// experiment's ratio (1/n) Σ‖e_i‖² / tr(C) is judged with the interval of `dims` effective dimensions.
Coverage coverage(const Mat6& C, double scale, long n, int experiments, double dims, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> g;
  const Mat6 chol = Eigen::LLT<Mat6>(scale * C).matrixL();
  Coverage cov;
  for (int k = 0; k < experiments; ++k) {
    double sum = 0;
    for (long i = 0; i < n; ++i) {
      Vec6 z;
      for (int m = 0; m < 6; ++m) z[m] = g(rng);
      sum += (chol * z).squaredNorm();
    }
    const double ratio = sum / static_cast<double>(n) / C.trace();
    const CrbVerdict v = crb_verdict(ratio, crb_ratio_interval(ratio, n, dims, 0.95));
    cov.inside += v == CrbVerdict::Consistent;
    cov.above += v == CrbVerdict::Above;
    cov.below += v == CrbVerdict::Below;
  }
  cov.inside /= experiments, cov.above /= experiments, cov.below /= experiments;
  return cov;
}
}  // namespace

TEST(ValidateCrbRatio, ChiSquareQuantileMatchesPublishedTables) {
  // NIST/SEMATECH e-Handbook of Statistical Methods, section 1.3.6.7.4 "Critical values of the chi-square
  // distribution" (the same values as Abramowitz & Stegun, Table 26.8), printed to 3 decimals: tolerance 5e-4.
  struct Row {
    double p, dof, value;
  };
  const Row rows[] = {{0.975, 10, 20.483}, {0.025, 10, 3.247},   {0.95, 1, 3.841},    {0.99, 5, 15.086},
                      {0.975, 30, 46.979}, {0.025, 30, 16.791},  {0.975, 100, 129.561}, {0.025, 100, 74.222},
                      {0.05, 2, 0.103},    {0.90, 20, 28.412}};
  for (const auto& r : rows) EXPECT_NEAR(chi2_quantile(r.p, r.dof), r.value, 5e-4) << "p " << r.p << ", dof " << r.dof;
  // Closed forms: χ²₂ is exponential with mean 2, quantile −2 ln(1 − p); a real dof lies between its neighbours.
  EXPECT_NEAR(chi2_quantile(0.3, 2), -2 * std::log(0.7), 1e-12);
  EXPECT_NEAR(chi2_quantile(0.9, 2), -2 * std::log(0.1), 1e-12);
  EXPECT_GT(chi2_quantile(0.975, 10.5), chi2_quantile(0.975, 10));
  EXPECT_LT(chi2_quantile(0.975, 10.5), chi2_quantile(0.975, 11));
}

TEST(ValidateCrbRatio, EffectiveDimensionsByHand) {
  // (Σλ)² / Σλ²: 6 for an isotropic C; diag(1, 1, 1, 1, 1, 3): 8² / 14 = 4.571428…; one dominant direction: → 1.
  EXPECT_NEAR(effective_dimensions(Mat6::Identity() * 2.5e-7), 6.0, 1e-12);
  Vec6 l;
  l << 1, 1, 1, 1, 1, 3;
  EXPECT_NEAR(effective_dimensions(rotated_covariance(l, 4)), 64.0 / 14.0, 1e-12);
  l << 1, 1e-9, 1e-9, 1e-9, 1e-9, 1e-9;
  EXPECT_NEAR(effective_dimensions(rotated_covariance(l, 5)), 1.0, 1e-8);
  EXPECT_EQ(effective_dimensions(Mat6::Constant(std::numeric_limits<double>::infinity())), 0.0);
  EXPECT_EQ(effective_dimensions(Mat6::Zero()), 0.0);
}

TEST(ValidateCrbRatio, IntervalAndVerdictsByHand) {
  // R = 1, n = 10, one effective dimension: ν = 10, [10 / χ²₀.₉₇₅(10), 10 / χ²₀.₀₂₅(10)] = [10 / 20.483, 10 / 3.247]
  // (NIST table, 3 decimals).
  const CrbRatioInterval ci = crb_ratio_interval(1.0, 10, 1.0, 0.95);
  EXPECT_DOUBLE_EQ(ci.dof, 10.0);
  EXPECT_NEAR(ci.lo, 10 / 20.483, 1e-4);
  EXPECT_NEAR(ci.hi, 10 / 3.247, 1e-3);
  EXPECT_EQ(crb_verdict(1.0, ci), CrbVerdict::Consistent);
  // The interval scales with R: R = 2.5 gives lo = 2.5·10/20.483 = 1.2205 > 1 (above); R = 0.3 gives
  // hi = 0.3·10/3.247 = 0.924 < 1 (below).
  EXPECT_EQ(crb_verdict(2.5, crb_ratio_interval(2.5, 10, 1.0)), CrbVerdict::Above);
  EXPECT_EQ(crb_verdict(0.3, crb_ratio_interval(0.3, 10, 1.0)), CrbVerdict::Below);
  // ν = n · dims: 200 estimates in 6 isotropic dimensions give ν = 1200 and an interval of about R (1 ± 1.96
  // √(2/1200)) = R (1 ± 0.08): R = 0.95 is consistent, R = 0.9 is below (the old band [0.8, 1.25] took both);
  // R = 1.3 is consistent with 5 estimates of one dimension and above with 2000.
  EXPECT_DOUBLE_EQ(crb_ratio_interval(0.9, 200, 6.0).dof, 1200.0);
  EXPECT_EQ(crb_verdict(0.95, crb_ratio_interval(0.95, 200, 6.0)), CrbVerdict::Consistent);
  EXPECT_EQ(crb_verdict(0.9, crb_ratio_interval(0.9, 200, 6.0)), CrbVerdict::Below);
  EXPECT_EQ(crb_verdict(1.3, crb_ratio_interval(1.3, 5, 1.0)), CrbVerdict::Consistent);
  EXPECT_EQ(crb_verdict(1.3, crb_ratio_interval(1.3, 2000, 1.0)), CrbVerdict::Above);
  // Undefined: no estimate, F singular (dims 0), a ratio that is not finite.
  EXPECT_EQ(crb_verdict(0.0, crb_ratio_interval(0.0, 0, 6.0)), CrbVerdict::Undefined);
  EXPECT_EQ(crb_verdict(1.0, crb_ratio_interval(1.0, 10, 0.0)), CrbVerdict::Undefined);
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_EQ(crb_verdict(inf, crb_ratio_interval(inf, 10, 6.0)), CrbVerdict::Undefined);
  EXPECT_STREQ(verdict_token(CrbVerdict::Above), "above");
  EXPECT_STREQ(verdict_words(CrbVerdict::Above), "above the bound (the estimator is not efficient here)");
  EXPECT_STREQ(verdict_words(CrbVerdict::Consistent), "consistent with the bound");
  EXPECT_STREQ(verdict_words(CrbVerdict::Below), "below the bound");
}

TEST(ValidateCrbRatio, CoverageOnTheExactGaussianIsNominal) {
  // 2000 experiments per case drawn from the exact Gaussian of an efficient estimator: the 95 % interval
  // contains 1 in 95 % of them, 2.5 % on each side, within 3.5 binomial standard errors
  // (√(0.95·0.05/2000) = 0.0049, √(0.025·0.975/2000) = 0.0035). Covariances: spread eigenvalues (a CRB of a
  // pose: rotations and translations mixed, ~2.4 effective dimensions), isotropic (exactly χ²₆ₙ) and one
  // dominant direction (exactly χ²ₙ); n = 10 (small, the approximation's hardest case) and 200 (the default).
  Vec6 spread;
  spread << 1.0, 0.5, 0.2, 0.05, 0.01, 0.002;
  const Mat6 cases[] = {rotated_covariance(spread, 1), Mat6::Identity(), rotated_covariance((Vec6() << 1, 1e-6, 1e-6, 1e-6, 1e-6, 1e-6).finished(), 2)};
  std::uint64_t seed = 11;
  for (const Mat6& C : cases)
    for (long n : {10L, 200L}) {
      const double dims = effective_dimensions(C);
      const Coverage cov = coverage(C, 1.0, n, 2000, dims, seed++);
      std::printf("dims %.3f, n %ld: inside %.4f, above %.4f, below %.4f\n", dims, n, cov.inside, cov.above, cov.below);
      EXPECT_NEAR(cov.inside, 0.95, 3.5 * 0.0049) << "n " << n << ", dims " << dims;
      EXPECT_NEAR(cov.above, 0.025, 3.5 * 0.0035) << "n " << n << ", dims " << dims;
      EXPECT_NEAR(cov.below, 0.025, 3.5 * 0.0035) << "n " << n << ", dims " << dims;
    }
}

TEST(ValidateCrbRatio, IgnoringTheEigenvaluesUndercovers) {
  // The same spread covariance judged as if it were isotropic (6 dimensions, ν = 6n): the interval is too
  // narrow by √(6 / 2.4), and it misses 1 in far more than 5 % of the experiments of an efficient estimator.
  Vec6 spread;
  spread << 1.0, 0.5, 0.2, 0.05, 0.01, 0.002;
  const Mat6 C = rotated_covariance(spread, 1);
  const Coverage cov = coverage(C, 1.0, 200, 2000, 6.0, 99);
  std::printf("judged as 6 dimensions: inside %.4f\n", cov.inside);
  EXPECT_LT(cov.inside, 0.85);
}

TEST(ValidateCrbRatio, PowerAgainstAnInefficientEstimator) {
  // Errors 1.5× the bound's covariance (ratio 1.5), 200 estimates, spread eigenvalues (ν ≈ 480): the interval
  // of R ≈ 1.5 ± 1.96·1.5·√(2/480) = 1.5 ± 0.19 lies above 1 in (nearly) every experiment; 0.6× the bound lies below.
  Vec6 spread;
  spread << 1.0, 0.5, 0.2, 0.05, 0.01, 0.002;
  const Mat6 C = rotated_covariance(spread, 1);
  EXPECT_GT(coverage(C, 1.5, 200, 500, effective_dimensions(C), 7).above, 0.99);
  EXPECT_GT(coverage(C, 0.6, 200, 500, effective_dimensions(C), 8).below, 0.99);
}
