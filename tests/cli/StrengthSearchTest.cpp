// critical-cohesion and factor-of-safety on the reference slope, against the paper and Bishop's method.
#include <gtest/gtest.h>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include "CommandRunner.hpp"

using namespace landslide::testing;
namespace fs = std::filesystem;

namespace {

const std::string kScene = std::string(LANDSLIDE_SOURCE_DIR) + "/data/scenes/zienkiewicz_slope.yaml";

TEST(CriticalCohesion, ReferenceSlopeAtQuarterMetreSpacingWithinPaperBracket) {
  // Paper: between 3 and 4 kPa; Zienkiewicz et al.: about 3 kPa; Bishop's simplified method: 3.02 kPa.
  const fs::path dir = freshScratch("cc025");
  const auto r = runLandslide("critical-cohesion " + kScene + " --out " + (dir / "search").string() +
                                  " --set sph.spacing=0.25 --low 2000 --high 5000 --tolerance 250",
                              dir);
  ASSERT_EQ(r.status, 0) << r.err;
  const auto s = nlohmann::json::parse(readAll(dir / "search" / "summary.json"));
  const double estimate = s["critical_cohesion"]["estimate"].get<double>();
  std::printf("critical cohesion at 0.25 m: %.0f Pa (stable at %.0f, failed at %.0f), Bishop %.0f Pa, %.0f s\n",
              estimate, s["critical_cohesion"]["stable_min"].get<double>(),
              s["critical_cohesion"]["failed_max"].get<double>(), s["bishop_critical_cohesion"].get<double>(),
              s["wall_time_s"].get<double>());
  EXPECT_GE(estimate, 2500.0);
  EXPECT_LE(estimate, 4000.0);
  EXPECT_LE(s["critical_cohesion"]["stable_min"].get<double>() - s["critical_cohesion"]["failed_max"].get<double>(),
            250.0);
  // Every trial restarted from the one gravity checkpoint, and the figure was drawn.
  for (const auto& run : s["runs"]) {
    const auto rs = nlohmann::json::parse(readAll(fs::path(run["dir"].get<std::string>()) / "summary.json"));
    EXPECT_EQ(rs["restarted_from"]["file"], s["gravity_checkpoint"]);
  }
  EXPECT_TRUE(fs::exists(dir / "search" / "displacement.png"));
  fs::remove_all(dir);
}

TEST(FactorOfSafety, StrengthReductionAgreesWithBishopAt10kPa) {
  // c = 10 kPa: Bishop's F is 1.38 for this slope. The SPH strength-reduction factor must bracket a
  // value within 10% of it.
  const fs::path dir = freshScratch("fos");
  const auto r = runLandslide("factor-of-safety " + kScene + " --out " + (dir / "fos").string() +
                                  " --set material.cohesion=10000 --low 1.0 --high 2.0 --tolerance 0.05",
                              dir);
  ASSERT_EQ(r.status, 0) << r.err;
  const auto s = nlohmann::json::parse(readAll(dir / "fos" / "summary.json"));
  const double F = s["factor_of_safety"]["estimate"].get<double>();
  const double bishop = s["bishop_factor_of_safety"].get<double>();
  std::printf("factor of safety at c = 10 kPa: SPH %.3f, Bishop %.3f\n", F, bishop);
  EXPECT_NEAR(bishop, 1.38, 0.02);
  EXPECT_NEAR(F / bishop, 1.0, 0.10);
  fs::remove_all(dir);
}

TEST(CriticalCohesion, BadSearchRangeIsRefused) {
  const fs::path dir = freshScratch("ccbad");
  const auto r = runLandslide("critical-cohesion " + kScene + " --out " + (dir / "x").string() + " --low 5000 --high 1000", dir);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("--low"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "x"));
  fs::remove_all(dir);
}

}  // namespace
