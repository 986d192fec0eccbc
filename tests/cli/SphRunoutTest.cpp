// The landslide with runout.method sph (issue 15): the reference slope at 3 kPa fails, its SPH run goes
// on past the decision with the residual cohesion until the mass is at rest, on one time axis in
// sph.pvd; the deposit is measured as the DEM's is and `landslide compare` takes it against the DEM
// reference (it differs: a continuum with c = 0 is not grains on a rigid slip plane, see the closing
// note); a stable slope ends after sph.failure with no run-out.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "CommandRunner.hpp"

using namespace landslide::testing;
namespace fs = std::filesystem;

namespace {
const std::string kRun = "run " + std::string(LANDSLIDE_SOURCE_DIR) + "/data/scenes/zienkiewicz_landslide.yaml" +
                         " --set runout.method=sph --quiet";
}

TEST(SphRunout, FailedReferenceSlopeRunsOutToRestAndIsMeasuredAsTheDemDeposit) {
  const fs::path dir = freshScratch("sph_runout");
  const CommandResult r = runLandslide(kRun + " --out " + (dir / "run").string(), dir);
  ASSERT_EQ(r.status, 0) << r.err;
  const auto s = nlohmann::json::parse(readAll(dir / "run" / "summary.json"));
  EXPECT_EQ(s["status"], "failed");
  std::vector<std::string> names;
  for (const auto& p : s["phases"]) names.push_back(p["name"]);
  EXPECT_EQ(names, (std::vector<std::string>{"sph.gravity", "sph.failure", "sph.runout", "transition", "deposit"}));
  const auto& runout_phase = s["phases"][2];
  EXPECT_EQ(runout_phase["status"], "at_rest");
  // One time axis: the run-out starts where the decision was taken and ends at rest.
  EXPECT_NEAR(runout_phase["start_time_s"].get<double>(), s["failure"]["time_s"].get<double>(), 1e-9);
  EXPECT_GT(runout_phase["end_time_s"].get<double>(), runout_phase["start_time_s"].get<double>() + 1.0);
  EXPECT_NEAR(s["simulated_time_s"].get<double>(), runout_phase["end_time_s"].get<double>(), 1e-9);
  EXPECT_FALSE(fs::exists(dir / "run" / "dem.pvd"));
  // The mobilised mass left the slip plane's lower exit behind: a run-out beyond the toe.
  const auto& ro = s["runout"];
  EXPECT_TRUE(ro["at_rest"].get<bool>());
  EXPECT_GT(ro["distance_m"].get<double>(), 1.0);
  EXPECT_GT(ro["front_x_m"].get<double>(), ro["lower_exit_x_m"].get<double>());
  // The front's speed by the DEM's rule (the leading 5% of the mobilised mass), against the paper's
  // Figure 6 (about 2 m/s), in the DEM landslide test's band.
  EXPECT_GE(ro["front_speed_max_m_s"].get<double>(), 1.0);
  EXPECT_LE(ro["front_speed_max_m_s"].get<double>(), 5.0);
  const double f = s["deposit"]["fraction_on_slip_plane"].get<double>();
  EXPECT_GT(f, 0.0);
  EXPECT_LT(f, 1.0);
  EXPECT_GT(s["transition"]["sph_mobilised_mass_kg"].get<double>(), 0.0);
  EXPECT_TRUE(fs::exists(dir / "run" / "analysis" / "deposit_profile.csv"));
  // `landslide compare` reads the SPH deposit against the DEM reference and says where they differ.
  const CommandResult cmp = runLandslide(
      "compare " + (dir / "run").string() + " " + std::string(LANDSLIDE_SOURCE_DIR) + "/data/reference/zienkiewicz_landslide",
      dir);
  EXPECT_EQ(cmp.status, 1) << cmp.out << cmp.err;
  EXPECT_NE(cmp.out.find("fraction"), std::string::npos) << cmp.out;
  // Its last checkpoint is inside the run-out stage, which cannot be resumed yet: refused, nothing written.
  const CommandResult re = runLandslide("run --restart " + (dir / "run" / "checkpoint.h5").string() + " --out " +
                                            (dir / "again").string(),
                                        dir);
  EXPECT_EQ(re.status, 2);
  EXPECT_NE(re.err.find("run-out stage"), std::string::npos) << re.err;
  EXPECT_FALSE(fs::exists(dir / "again"));
  fs::remove_all(dir);
}

TEST(SphRunout, StableSlopeEndsAfterTheFailurePhaseWithNoRunout) {
  const fs::path dir = freshScratch("sph_runout_stable");
  const CommandResult r = runLandslide(kRun + " --set material.cohesion=30000 --out " + (dir / "run").string(), dir);
  ASSERT_EQ(r.status, 0) << r.err;
  const auto s = nlohmann::json::parse(readAll(dir / "run" / "summary.json"));
  EXPECT_EQ(s["status"], "stable");
  ASSERT_EQ(s["phases"].size(), 2u);
  EXPECT_EQ(s["phases"][1]["name"], "sph.failure");
  EXPECT_FALSE(s.contains("runout"));
  EXPECT_FALSE(s["stages"].contains("runout"));
  fs::remove_all(dir);
}
