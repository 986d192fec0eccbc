// critical-cohesion and factor-of-safety on the reference slope, against the paper and Bishop's method.
#include <gtest/gtest.h>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include "CommandRunner.hpp"
#include "landslide/geomech/LimitEquilibrium.hpp"

using namespace landslide::testing;
namespace fs = std::filesystem;

namespace {

const std::string kScene = std::string(LANDSLIDE_SOURCE_DIR) + "/data/scenes/zienkiewicz_slope.yaml";

// Bishop's critical cohesion of the reference slope, from the limit-equilibrium code (not from the search's
// summary): 10 m, 2:1, phi 20 deg, rho 2038 kg/m^3, g 9.81.
double bishopCriticalCohesionOfTheReferenceSlope() {
  landslide::SlopeGeometry g;
  g.surface = {{0, 10}, {15, 10}, {35, 0}, {50, 0}};
  g.base = 0.0;
  return landslide::criticalCohesionLem(g, landslide::SoilStrength{2038.0 * 9.81, 0.0, 20.0}, 1.0);
}

TEST(CriticalCohesion, ReferenceSlopeAtQuarterMetreSpacingWithinPaperBracket) {
  // Paper: between 3 and 4 kPa; Zienkiewicz et al.: about 3 kPa; Bishop's simplified method here: 3.03 kPa.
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
  // The bracket itself inside the paper's 3-4 kPa, and within 10% of Bishop on the same geometry.
  EXPECT_GE(s["critical_cohesion"]["failed_max"].get<double>(), 3000.0);
  EXPECT_LE(s["critical_cohesion"]["stable_min"].get<double>(), 4000.0);
  const double bishop = bishopCriticalCohesionOfTheReferenceSlope();
  EXPECT_NEAR(estimate / bishop, 1.0, 0.10);
  EXPECT_NEAR(s["bishop_critical_cohesion"].get<double>(), bishop, 1.0);  // the summary reports the same
  EXPECT_LE(s["critical_cohesion"]["stable_min"].get<double>() - s["critical_cohesion"]["failed_max"].get<double>(),
            250.0);
  // Every trial restarted from the one gravity checkpoint and was decided by the critical-point rule
  // (none by a breakdown, none by time.end), and the figure was drawn.
  EXPECT_TRUE(s["breakdowns"].empty()) << s["breakdowns"].dump();
  for (const auto& run : s["runs"]) {
    const auto rs = nlohmann::json::parse(readAll(fs::path(run["dir"].get<std::string>()) / "summary.json"));
    EXPECT_EQ(rs["restarted_from"]["file"], s["gravity_checkpoint"]);
    EXPECT_EQ(run["decided_by"], "critical_point") << run.dump();
  }
  EXPECT_TRUE(fs::exists(dir / "search" / "displacement.png"));
  fs::remove_all(dir);
}

TEST(FactorOfSafety, StrengthReductionAgreesWithBishopAt10kPa) {
  // c = 10 kPa: Bishop's F is 1.38 for this slope. The SPH strength-reduction factor must bracket a
  // value within 10% of it, every trial decided by the critical-point rule. (The search range ends at
  // 1.6: at F = 2 the weakened slope slides away with no critical point, and the SPH breaks down, a
  // density collapse at the toe at t = 4.1 s, before deciding; that breakdown used to count as a
  // failure and set the upper end of the bracket. Large-deformation SPH is issue 15.)
  const fs::path dir = freshScratch("fos");
  const auto r = runLandslide("factor-of-safety " + kScene + " --out " + (dir / "fos").string() +
                                  " --set material.cohesion=10000 --low 1.0 --high 1.6 --tolerance 0.05",
                              dir);
  ASSERT_EQ(r.status, 0) << r.err;
  const auto s = nlohmann::json::parse(readAll(dir / "fos" / "summary.json"));
  const double F = s["factor_of_safety"]["estimate"].get<double>();
  const double bishop = s["bishop_factor_of_safety"].get<double>();
  std::printf("factor of safety at c = 10 kPa: SPH %.3f, Bishop %.3f\n", F, bishop);
  EXPECT_NEAR(bishop, 1.38, 0.02);
  EXPECT_NEAR(F / bishop, 1.0, 0.10);
  EXPECT_TRUE(s["breakdowns"].empty()) << s["breakdowns"].dump();
  for (const auto& run : s["runs"]) EXPECT_EQ(run["decided_by"], "critical_point") << run.dump();
  fs::remove_all(dir);
}

// A trial that breaks down numerically is no failed slope: it is run again at half the CFL, and when
// that breaks down too the search stops undecided and says so (it used to count the breakdown as a
// failure, so a breakdown could set the bracket). A soil of E = 0.1 MPa under the stress of the stiff
// soil's gravity stage breaks down at any time step.
TEST(CriticalCohesion, ABreakdownDecidesNothingAndIsReported) {
  const fs::path dir = freshScratch("ccbreak");
  ASSERT_EQ(runLandslide("run " + kScene + " --quiet --out " + (dir / "g").string() +
                             " --set loading.mode=gravity --set sph.spacing=1.0",
                         dir).status,
            0);
  const auto r = runLandslide("critical-cohesion " + kScene + " --restart " + (dir / "g" / "checkpoint_gravity.h5").string() +
                                  " --out " + (dir / "s").string() +
                                  " --set sph.spacing=1.0 --set material.youngs_modulus=1e5 --low 1000 --high 30000",
                              dir);
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_NE(r.out.find("broke down numerically"), std::string::npos) << r.out;
  const auto s = nlohmann::json::parse(readAll(dir / "s" / "summary.json"));
  EXPECT_FALSE(s["bracketed"].get<bool>());
  EXPECT_TRUE(s["critical_cohesion"]["estimate"].is_null());
  EXPECT_TRUE(s["critical_cohesion"]["failed_max"].is_null());  // the breakdown set no bound
  EXPECT_NEAR(s["broke_down_at"].get<double>(), 1000.0, 1e-9);
  ASSERT_EQ(s["runs"].size(), 1u);
  const auto& run = s["runs"][0];
  EXPECT_TRUE(run["retried"].get<bool>());
  EXPECT_TRUE(run["broke_down"].get<bool>());
  EXPECT_FALSE(run["failed"].get<bool>());
  EXPECT_NEAR(run["cfl"].get<double>(), 0.1, 1e-12);  // half the scene's 0.2
  EXPECT_NE(run["error"].get<std::string>().find("P-wave"), std::string::npos);
  ASSERT_EQ(s["breakdowns"].size(), 1u);
  EXPECT_FALSE(s["breakdowns"][0]["recovered"].get<bool>());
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
