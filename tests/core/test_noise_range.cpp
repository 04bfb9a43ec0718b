// noise_sigma_ok: the σ with which F = Lᵀ S L can be formed, checked through NoiseModel and F itself.
#include "vsing/core/noise_range.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "vsing/core/fisher.h"
#include "vsing/core/interaction.h"
#include "vsing/core/projection.h"

namespace vsing {
namespace {

TEST(NoiseRange, BoundsAreInsideNaNAndInfinityOutside) {
  EXPECT_TRUE(noise_sigma_ok(1e-20));
  EXPECT_TRUE(noise_sigma_ok(1.0));
  EXPECT_TRUE(noise_sigma_ok(1e20));
  for (double s : {0.0, -1.0, 1e-300, 9.9e-21, 1.01e20, std::numeric_limits<double>::infinity(),
                   std::numeric_limits<double>::quiet_NaN()})
    EXPECT_FALSE(noise_sigma_ok(s)) << s;
  EXPECT_THROW(NoiseModel::uniform(3, 1e-300), Error);
  EXPECT_THROW(NoiseModel::from_pixels(3, 1e-25, 800, 800), Error);  // σ = 1.25e-28 normalized
}

TEST(NoiseRange, FAtTheBoundsIsFiniteAndScalesAsOneOverSigmaSquared) {
  // Three points seen from 0.5 m: F(σ) = F(1) / σ² entry by entry (S = I/σ²; σ a power of ten, so 1/σ² is
  // within 1 ulp of 10^±40 and the products stay exact to a few ulps), and every entry finite at both bounds.
  const Points3 p = {{0.10, 0.0, 0.0}, {-0.05, 0.08, 0.0}, {-0.07, -0.06, 0.0}};
  const MatX6 L = interaction_matrix(observe(look_at({0.3, 0.2, 0.4}, {0.0, 0.0, 0.0}), p));
  const Mat6 F1 = fisher_information(L, NoiseModel::uniform(3, 1.0).information_diagonal());
  for (double s : {kMinNoiseSigma, kMaxNoiseSigma}) {
    const Mat6 F = fisher_information(L, NoiseModel::uniform(3, s).information_diagonal());
    ASSERT_TRUE(F.allFinite()) << s;
    for (int i = 0; i < 6; ++i)
      for (int j = 0; j < 6; ++j) EXPECT_NEAR(F(i, j) * s * s, F1(i, j), 1e-14 * F1.cwiseAbs().maxCoeff()) << s;
  }
  // Beyond the lower bound by far, S overflows: the check is what keeps inf out of F.
  EXPECT_FALSE(std::isfinite(1.0 / (1e-300 * 1e-300)));
}

}  // namespace
}  // namespace vsing
