// `landslide lem` on published slopes.
#include <gtest/gtest.h>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include "CommandRunner.hpp"

using namespace landslide::testing;

TEST(LemCommand, GriffithsAndLaneSlopeFactorOfSafety) {
  const auto dir = freshScratch("lem_gl");
  const auto r = runLandslide("lem " + std::string(LANDSLIDE_SOURCE_DIR) + "/data/scenes/griffiths_lane_1999.yaml --json", dir);
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_NEAR(j["factor_of_safety"].get<double>(), 1.38, 0.02);
  for (const char* k : {"xc", "yc", "radius"}) EXPECT_TRUE(j["circle"].contains(k)) << k;
}

TEST(LemCommand, ReferenceSlopeCriticalCohesionNearThreeKilopascals) {
  // Zienkiewicz et al. (1975) found the slope unstable below about 3 kPa.
  const auto dir = freshScratch("lem_z");
  const auto r = runLandslide(
      "lem " + std::string(LANDSLIDE_SOURCE_DIR) + "/data/scenes/zienkiewicz_slope.yaml --json --critical-cohesion", dir);
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_NEAR(j["critical_cohesion"].get<double>(), 3000.0, 150.0);
  // At the scene's own c = 3 kPa the slope is at its limit.
  EXPECT_NEAR(j["factor_of_safety"].get<double>(), 1.0, 0.02);
}
