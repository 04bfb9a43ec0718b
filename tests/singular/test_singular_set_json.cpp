// singular_set.json from the typed SingularSet: every field the struct holds, in the units and with the nulls
// the docs promise (docs/commands.md, singular-set).
#include "vsing/singular/singular_set_json.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>

namespace vsing::singular {
namespace {

TEST(SingularSetJson, FourPointsCarryEveryCentreAndTheEliminantCounts) {
  // IJCV 2021 scene 1 (Pascual-Escudero et al., config.yaml): two real centres (sympy Gröbner reference,
  // data/singular_set/ijcv_reference_centres.csv).
  const Points3 p = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0.6, 0.4, 0), Vec3(0.3, 0.9, 0.3)};
  const SingularSet s = singular_set(p);
  const nlohmann::json j = to_json(s);
  EXPECT_EQ(j["n_points"].get<int>(), 4);
  EXPECT_EQ(j["kind"].get<std::string>(), "points");
  EXPECT_EQ(j["certified"].get<bool>(), s.certified);
  EXPECT_EQ(j["count"].get<std::size_t>(), s.centres.size());
  ASSERT_EQ(j["centres"].size(), s.centres.size());
  EXPECT_EQ(j["eliminant_degree"].get<int>(), s.eliminant_degree);
  EXPECT_EQ(j["real_pairs"].get<int>() + j["complex_pairs"].get<int>(), s.real_pairs + s.complex_pairs);
  EXPECT_FALSE(j.contains("cylinder"));
  for (std::size_t i = 0; i < s.centres.size(); ++i) {
    const auto& c = j["centres"][i];
    for (int k = 0; k < 3; ++k) {
      EXPECT_EQ(c["position"][k].get<double>(), s.centres[i].position[k]);  // written at full precision
      EXPECT_EQ(c["mirror"][k].get<double>(), s.centres[i].mirror[k]);
    }
    EXPECT_EQ(c["error_bound"].get<double>(), s.centres[i].error_bound);
    EXPECT_EQ(c["pair"].get<int>(), s.centres[i].pair);
  }
  EXPECT_EQ(j["largest_sigma_ratio"].get<double>(), s.largest_sigma_ratio());
}

TEST(SingularSetJson, ThreePointsWriteTheCylinderAndNoEliminant) {
  // Right triangle with legs 1: circumcentre (0.5, 0.5, 0), circumradius √2 / 2.
  const SingularSet s = singular_set({Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0)});
  const nlohmann::json j = to_json(s);
  EXPECT_EQ(j["kind"].get<std::string>(), "cylinder");
  ASSERT_TRUE(j.contains("cylinder"));
  EXPECT_NEAR(j["cylinder"]["radius"].get<double>(), std::sqrt(0.5), 1e-15);
  EXPECT_NEAR(j["cylinder"]["center"][0].get<double>(), 0.5, 1e-15);
  EXPECT_NEAR(std::abs(j["cylinder"]["axis"][2].get<double>()), 1.0, 1e-15);
  EXPECT_FALSE(j.contains("eliminant_degree"));
  EXPECT_EQ(j["count"].get<int>(), 0);
}

TEST(SingularSetJson, NonFiniteRatiosAreNull) {
  // A centre at an object point has no σ (L undefined there): JSON has no NaN, so the field is null.
  SingularSet s;
  s.n_points = 4;
  SingularCentre c;
  c.sigma_min = std::numeric_limits<double>::quiet_NaN();
  c.sigma_ratio = std::numeric_limits<double>::quiet_NaN();
  s.centres.push_back(c);
  const nlohmann::json j = to_json(s);
  EXPECT_TRUE(j["centres"][0]["sigma_min"].is_null());
  EXPECT_TRUE(j["centres"][0]["sigma_ratio"].is_null());
}

}  // namespace
}  // namespace vsing::singular
