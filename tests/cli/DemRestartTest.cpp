// DEM checkpoints: a DEM run restarted from the middle of its run-out matches the unbroken run, a run
// stopped by the guard leaves a checkpoint of its last good state that a corrected scene continues
// from, and checkpoints that do not fit are refused before anything is written.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "BadCheckpointFixture.hpp"
#include "CommandRunner.hpp"
#include "landslide/io/Checkpoint.hpp"

using namespace landslide::testing;
namespace fs = std::filesystem;

namespace {

const std::string kScenes = std::string(LANDSLIDE_SOURCE_DIR) + "/data/scenes/";
const std::string kColumn = kScenes + "dem_column_collapse.yaml";
// Aspect ratio 0.5: about 190 spheres; the column settles until t = 0.43 s, then runs out.
const std::string kSmall = " --quiet --set column.height=0.05 --set output.interval=0.1";

template <class V>
double maxDifference(const std::vector<V>& a, const std::vector<V>& b) {
  double d = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) d = std::max(d, (a[i] - b[i]).cwiseAbs().maxCoeff());
  return d;
}

TEST(DemRestart, RestartedMidRunoutMatchesUnbrokenRun) {
  const fs::path dir = freshScratch("dem_restart");
  ASSERT_EQ(runLandslide("run " + kColumn + " --out " + (dir / "whole").string() + kSmall + " --set time.end=0.8", dir)
                .status,
            0);
  // Stopped by time.end at 0.6 s, in the run-out (the gate opens at 0.43 s) ...
  ASSERT_EQ(runLandslide("run " + kColumn + " --out " + (dir / "first").string() + kSmall + " --set time.end=0.6", dir)
                .status,
            0);
  // The one checkpoint format: a DEM set-up's holds its phase's DEM state and no SPH state.
  const auto first = landslide::io::readCheckpoint(dir / "first" / "checkpoint.h5");
  EXPECT_FALSE(first.sph.has_value());
  ASSERT_TRUE(first.pipeline.has_value());
  EXPECT_EQ(first.pipeline->phase, "runout");
  EXPECT_EQ(first.pipeline->dem.progress.phase, "runout");
  EXPECT_GT(first.pipeline->dem.pair_contacts.size(), 100u) << "a restart in the middle of a dense flow";
  // ... and continued from its checkpoint to the same end.
  const auto r = runLandslide("run --restart " + (dir / "first" / "checkpoint.h5").string() + " --out " +
                                  (dir / "second").string() + " --quiet --set time.end=0.8",
                              dir);
  ASSERT_EQ(r.status, 0) << r.err;

  const auto whole = landslide::io::readCheckpoint(dir / "whole" / "checkpoint.h5").pipeline->dem;
  const auto second = landslide::io::readCheckpoint(dir / "second" / "checkpoint.h5").pipeline->dem;
  EXPECT_EQ(whole.step, second.step);
  ASSERT_EQ(whole.position.size(), second.position.size());
  // The same arithmetic in the same order, from the same contact histories: equal to round-off
  // (in fact bit for bit) on positions of ~0.1 m and speeds of ~0.5 m/s.
  EXPECT_LT(maxDifference(whole.position, second.position), 1e-14);
  EXPECT_LT(maxDifference(whole.velocity, second.velocity), 1e-14);
  EXPECT_LT(maxDifference(whole.angular_momentum, second.angular_momentum), 1e-20);
  EXPECT_LT(maxDifference(whole.orientation, second.orientation), 1e-14);
  ASSERT_EQ(whole.pair_contacts.size(), second.pair_contacts.size());
  double dh = 0.0;
  for (std::size_t k = 0; k < whole.pair_contacts.size(); ++k) {
    EXPECT_EQ(whole.pair_contacts[k].key, second.pair_contacts[k].key);
    dh = std::max(dh, (whole.pair_contacts[k].history.tangential - second.pair_contacts[k].history.tangential).norm());
  }
  EXPECT_LT(dh, 1e-18) << "m, tangential springs of ~1e-6 m";

  const auto a = nlohmann::json::parse(readAll(dir / "whole" / "summary.json"));
  const auto b = nlohmann::json::parse(readAll(dir / "second" / "summary.json"));
  EXPECT_NEAR(a["runout"]["final_length_m"].get<double>(), b["runout"]["final_length_m"].get<double>(), 1e-12);
  EXPECT_NEAR(a["deposit"]["initial_height_m"].get<double>(), b["deposit"]["initial_height_m"].get<double>(), 1e-15);
  EXPECT_NEAR(a["release"]["time_s"].get<double>(), b["release"]["time_s"].get<double>(), 1e-15);
  EXPECT_EQ(b["restarted_from"]["phase"], "runout");
  EXPECT_EQ(b["restarted_from"]["file"], (dir / "first" / "checkpoint.h5").string());
  fs::remove_all(dir);
}

TEST(DemRestart, GuardFailureLeavesACheckpointOfTheLastGoodStateToGoOnFrom) {
  const fs::path dir = freshScratch("dem_guard_restart");
  // An overlap bound no contact can meet trips the guard at the first collisions.
  const auto r = runLandslide("run " + kColumn + " --out " + (dir / "failed").string() +
                                  " --quiet --set dem.max_overlap_ratio=1e-6 --set output.interval=0.002",
                              dir);
  ASSERT_EQ(r.status, 1) << r.err;
  EXPECT_NE(r.err.find("checkpoint.h5"), std::string::npos) << r.err;
  const auto s = nlohmann::json::parse(readAll(dir / "failed" / "summary.json"));
  const auto c = landslide::io::readCheckpoint(dir / "failed" / "checkpoint.h5").pipeline->dem;
  // The checkpoint is the state of the last snapshot, and the summary reports that state.
  EXPECT_NEAR(s["simulated_time_s"].get<double>(), c.time, 1e-15);
  const std::string pvd = readAll(dir / "failed" / "dem.pvd");
  const auto at = pvd.rfind("timestep=\"");
  ASSERT_NE(at, std::string::npos);
  EXPECT_NEAR(std::stod(pvd.substr(at + 10)), c.time, 1e-9);
  // ... taken after the start and before the step that failed (the message says when that was).
  const auto when = r.err.find(", t = ");
  ASSERT_NE(when, std::string::npos) << r.err;
  const double t_fail = std::stod(r.err.substr(when + 6));
  EXPECT_GT(c.time, 0.0);
  EXPECT_LT(c.time, t_fail);
  // With the bound back at its default the run goes on from there.
  const auto g = runLandslide("run --restart " + (dir / "failed" / "checkpoint.h5").string() + " --out " +
                                  (dir / "continued").string() +
                                  " --quiet --set dem.max_overlap_ratio=0.25 --set dem.settle_time=0.15 --set time.end=0.2",
                              dir);
  ASSERT_EQ(g.status, 0) << g.err;
  const auto t = nlohmann::json::parse(readAll(dir / "continued" / "summary.json"));
  EXPECT_NEAR(t["restarted_from"]["time_s"].get<double>(), c.time, 1e-15);
  EXPECT_GT(t["steps"].get<int>(), 0);
  fs::remove_all(dir);
}

TEST(DemRestart, EarlierDemFormatStillRestarts) {
  // A DEM run's checkpoint in the format DEM runs wrote before the one checkpoint format
  // (data/reference/README.md): it reads as a phase's DEM state and the run goes on from it.
  const fs::path file = fs::path(LANDSLIDE_SOURCE_DIR) / "data/reference/checkpoints/dem_column_format1.h5";
  const auto c = landslide::io::readCheckpoint(file);
  EXPECT_FALSE(c.sph.has_value());
  ASSERT_TRUE(c.pipeline.has_value());
  // What the run that wrote it reported (its summary.json): 96 spheres in the run-out at t = 0.020 s.
  EXPECT_EQ(c.pipeline->phase, "runout");
  EXPECT_NEAR(c.pipeline->dem.time, 0.02, 1e-4);
  EXPECT_EQ(c.pipeline->dem.position.size(), 96u);
  const fs::path dir = freshScratch("dem_format1");
  const auto r = runLandslide("run --restart " + file.string() + " --out " + (dir / "go_on").string() +
                                  " --quiet --set time.end=0.03",
                              dir);
  ASSERT_EQ(r.status, 0) << r.err;
  const auto s = nlohmann::json::parse(readAll(dir / "go_on" / "summary.json"));
  EXPECT_NEAR(s["restarted_from"]["time_s"].get<double>(), c.pipeline->dem.time, 1e-15);
  EXPECT_GT(s["simulated_time_s"].get<double>(), 0.0299);
  // What it writes is the one format: the same grains, now in the pipeline group.
  const auto w = landslide::io::readCheckpoint(dir / "go_on" / "checkpoint.h5");
  EXPECT_FALSE(w.sph.has_value());
  ASSERT_TRUE(w.pipeline.has_value());
  EXPECT_EQ(w.pipeline->dem.position.size(), c.pipeline->dem.position.size());
  EXPECT_EQ(w.format_version, landslide::io::kCheckpointFormatVersion);
  fs::remove_all(dir);
}

class BadDemCheckpoint : public BadCheckpointFixture {
 protected:
  void SetUp() override {
    dir_ = freshScratch("bad_dem_ckpt");
    ASSERT_EQ(runLandslide("run " + kColumn + " --quiet --out " + (dir_ / "good").string() +
                               " --set dem.settle_time=0.01 --set time.end=0.02",
                           dir_)
                  .status,
              0);
    good_ = dir_ / "good" / "checkpoint.h5";
  }
};

TEST_F(BadDemCheckpoint, OtherWallsAreRefused) {
  // A packing has no end wall: the checkpoint's four walls do not fit its three.
  expectRejected(restartFrom(good_, " --set dem.setup=packing"), "walls");
}

TEST_F(BadDemCheckpoint, SphSceneIsRefused) {
  expectRejected(restartFrom(good_, " --set solver=sph"), "not solver: dem");
}

TEST_F(BadDemCheckpoint, TruncatedIsRefused) { expectTruncatedCopyRejected(); }

TEST_F(BadDemCheckpoint, OtherFormatVersionIsRefused) {
  auto c = landslide::io::readCheckpoint(good_);
  c.format_version = 99;
  landslide::io::writeCheckpoint(dir_ / "future.h5", c);
  expectRejected(restartFrom(dir_ / "future.h5"), "format version 99");
}

TEST_F(BadDemCheckpoint, StrengthSearchRefusesADemCheckpoint) {
  const auto r = runLandslide("critical-cohesion " + kScenes + "zienkiewicz_slope.yaml --restart " +
                                  good_.string() + " --out " + (dir_ / "out").string(),
                              dir_);
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find("DEM checkpoint"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir_ / "out"));
}

}  // namespace
