// Tests of vsing/core/fisher: S from normalized and pixel noise, F = Lᵀ S L.
#include "vsing/core/fisher.h"

#include <gtest/gtest.h>

#include "vsing/core/interaction.h"

using namespace vsing;

TEST(Fisher, InformationDiagonalInterleavesXAndY) {
  NoiseModel m;
  m.sigma_x = Eigen::Vector2d(0.5, 2.0);
  m.sigma_y = Eigen::Vector2d(0.25, 1.0);
  const VecX s = m.information_diagonal();
  ASSERT_EQ(s.size(), 4);
  EXPECT_DOUBLE_EQ(s[0], 4.0);
  EXPECT_DOUBLE_EQ(s[1], 16.0);
  EXPECT_DOUBLE_EQ(s[2], 0.25);
  EXPECT_DOUBLE_EQ(s[3], 1.0);
  EXPECT_FALSE(m.is_isotropic());
  EXPECT_TRUE(NoiseModel::uniform(3, 0.1).is_isotropic());
}

TEST(Fisher, PixelNoiseIsDividedByTheFocalLength) {
  const NoiseModel m = NoiseModel::from_pixels(3, 1.0, 800.0, 400.0);
  EXPECT_DOUBLE_EQ(m.sigma_x[1], 1.0 / 800.0);
  EXPECT_DOUBLE_EQ(m.sigma_y[2], 1.0 / 400.0);
  EXPECT_THROW(NoiseModel::from_pixels(3, 1.0, 0.0, 400.0), Error);
  EXPECT_THROW(NoiseModel::uniform(3, -1.0), Error);
  EXPECT_THROW(NoiseModel::uniform(3, std::nan("")), Error);
}

TEST(Fisher, FisherIsLtSL) {
  const Mat26 L = interaction_point(0.1, -0.2, 0.5);
  const VecX s = Eigen::Vector2d(4.0, 9.0);
  const Mat6 F = fisher_information(MatX6(L), s);
  // Independent form: sum of rank-one terms s_r L_rᵀ L_r.
  const Mat6 G = 4.0 * L.row(0).transpose() * L.row(0) + 9.0 * L.row(1).transpose() * L.row(1);
  EXPECT_LT((F - G).norm(), 1e-14);
  EXPECT_LT((F - F.transpose()).norm(), 1e-15);
}
