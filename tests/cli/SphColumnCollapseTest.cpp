// The SPH column collapse scene through `landslide run` (data/scenes/column_collapse.yaml, Bui et al.
// 2008, a = 0.5): it runs to rest, reports run-out and deposit as the DEM column does, the column's
// top at the back wall keeps its height (a < 0.65: the back of the column never moves, Lube et al.
// 2005), the soil stays in the tank, runout.front_thickness leaves a thinner sheet out of the front;
// and a surface polyline that runs backwards is refused.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "CommandRunner.hpp"

using namespace landslide::testing;

namespace {
const std::string kScene = std::string(LANDSLIDE_SOURCE_DIR) + "/data/scenes/column_collapse.yaml";
}

TEST(SphColumnCollapse, RunsToRestWithTheTopAtTheBackWallKeptAndTheMassInTheTank) {
  const auto scratch = freshScratch("sph_column");
  const auto r = runLandslide("run " + kScene + " --out " + (scratch / "run").string() + " --quiet", scratch);
  ASSERT_EQ(r.status, 0) << r.err;
  const auto s = nlohmann::json::parse(readAll(scratch / "run" / "summary.json"));
  EXPECT_EQ(s["status"], "completed");
  EXPECT_TRUE(s["rest"]["reached"].get<bool>());
  EXPECT_LT(s["rest"]["time_s"].get<double>(), 1.5);
  const auto& run = s["runout"];
  const auto& dep = s["deposit"];
  EXPECT_NEAR(run["initial_length_m"].get<double>(), 0.2, 1e-9);
  EXPECT_NEAR(dep["initial_height_m"].get<double>(), 0.1, 1e-9);
  EXPECT_NEAR(dep["aspect_ratio"].get<double>(), 0.5, 1e-9);
  // a = 0.5 < 0.65: the top at the back wall stays at its initial height (within 3%).
  EXPECT_NEAR(dep["final_height_m"].get<double>() / dep["initial_height_m"].get<double>(), 1.0, 0.03);
  // It spread, and stayed in the 0.5 m tank; normalised = (L - L0) / L0.
  const double L = run["final_length_m"].get<double>();
  EXPECT_GT(L, 0.25);
  EXPECT_LE(L, 0.5 + 1e-9);
  EXPECT_NEAR(run["normalised"].get<double>(), (L - 0.2) / 0.2, 1e-9);
  EXPECT_NEAR(s["references"]["lube_2005_normalised_runout"].get<double>(), 0.6, 1e-12);
  EXPECT_NEAR(run["front_thickness_m"].get<double>(), 0.25 * 0.005, 1e-12);  // a quarter spacing
  // runout.front_thickness: a front that counts only deposit 10 mm thick (two spacings) or more leaves
  // the spreading sheet out (one particle thick, 5 mm): a shorter run-out, still past the column.
  const auto r2 = runLandslide("run " + kScene + " --out " + (scratch / "thick").string() +
                                   " --quiet --set runout.front_thickness=0.01",
                               scratch);
  ASSERT_EQ(r2.status, 0) << r2.err;
  const auto s2 = nlohmann::json::parse(readAll(scratch / "thick" / "summary.json"));
  EXPECT_NEAR(s2["runout"]["front_thickness_m"].get<double>(), 0.01, 1e-12);
  const double L2 = s2["runout"]["final_length_m"].get<double>();
  EXPECT_LT(L2, L - 0.01);
  EXPECT_GT(L2, 0.25);
  EXPECT_GT(s2["deposit"]["detached_particles"].get<double>(), dep["detached_particles"].get<double>());
  std::filesystem::remove_all(scratch);
}

TEST(SphColumnCollapse, SurfaceRunningBackwardsIsRefusedNamingTheKey) {
  const auto scratch = freshScratch("sph_column_bad");
  const auto out = scratch / "run";
  const auto r = runLandslide("run " + kScene + " --out " + out.string() +
                                  " --set 'geometry.surface=[[0, 0.1], [0.2, 0.1], [0.15, 0], [0.5, 0]]'",
                              scratch);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("geometry.surface"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("must not decrease"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(out));
  const auto r3 = runLandslide("run " + kScene + " --out " + out.string() +
                                   " --set 'geometry.surface=[[0, 0.1], [0.2, 0.1], [0.2, 0.05], [0.2, 0], [0.5, 0]]'",
                               scratch);
  EXPECT_EQ(r3.status, 2);
  EXPECT_NE(r3.err.find("three points on one vertical"), std::string::npos) << r3.err;
  EXPECT_FALSE(std::filesystem::exists(out));
  const auto r4 = runLandslide("run " + kScene + " --out " + out.string() + " --set runout.front_thickness=-0.01", scratch);
  EXPECT_EQ(r4.status, 2);
  EXPECT_NE(r4.err.find("runout.front_thickness"), std::string::npos) << r4.err;
  EXPECT_FALSE(std::filesystem::exists(out));
  std::filesystem::remove_all(scratch);
}
