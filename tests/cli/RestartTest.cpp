// HDF5 checkpoints: a restarted run matches an unbroken one, and bad checkpoints get clear errors.
#include <gtest/gtest.h>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include "BadCheckpointFixture.hpp"
#include "CommandRunner.hpp"
#include "landslide/io/Checkpoint.hpp"

using namespace landslide::testing;
namespace fs = std::filesystem;

namespace {

const std::string kScene = std::string(LANDSLIDE_SOURCE_DIR) + "/data/scenes/zienkiewicz_slope.yaml";

double maxDifference(const std::vector<landslide::Vec3>& a, const std::vector<landslide::Vec3>& b) {
  double d = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) d = std::max(d, (a[i] - b[i]).cwiseAbs().maxCoeff());
  return d;
}

TEST(Restart, RestartedRunMatchesUnbrokenRun) {
  const fs::path dir = freshScratch("restart");
  const std::string common = " --quiet --set time.end=3.0 --set failure.stop_on_decision=false";
  ASSERT_EQ(runLandslide("run " + kScene + " --out " + (dir / "whole").string() + common, dir).status, 0);
  // Broken at t = 1.8 s, inside the failure stage (the cohesion drops at about 1.3 s) ...
  ASSERT_EQ(runLandslide("run " + kScene + " --out " + (dir / "first").string() +
                             " --quiet --set time.end=1.8 --set failure.stop_on_decision=false",
                         dir)
                .status,
            0);
  // ... and continued from its checkpoint to the same end time.
  const auto r = runLandslide("run --restart " + (dir / "first" / "checkpoint.h5").string() + " --out " +
                                  (dir / "second").string() + " --quiet --set time.end=3.0",
                              dir);
  ASSERT_EQ(r.status, 0) << r.err;

  const auto whole = landslide::io::readCheckpoint(dir / "whole" / "checkpoint.h5");
  const auto second = landslide::io::readCheckpoint(dir / "second" / "checkpoint.h5");
  ASSERT_TRUE(whole.sph.has_value() && second.sph.has_value());
  EXPECT_EQ(whole.sph->step, second.sph->step);
  EXPECT_NEAR(whole.sph->time, second.sph->time, 1e-12);
  // The same arithmetic in the same order: identical to round-off (1e-12 m on positions of ~10 m).
  EXPECT_LT(maxDifference(whole.sph->position, second.sph->position), 1e-12);
  EXPECT_LT(maxDifference(whole.sph->velocity, second.sph->velocity), 1e-12);
  double ds = 0.0;
  for (std::size_t i = 0; i < whole.sph->stress.size(); ++i)
    ds = std::max(ds, (whole.sph->stress[i] - second.sph->stress[i]).cwiseAbs().maxCoeff());
  EXPECT_LT(ds, 1e-6) << "Pa, on stresses of ~2e5 Pa";

  const auto a = nlohmann::json::parse(readAll(dir / "whole" / "summary.json"));
  const auto b = nlohmann::json::parse(readAll(dir / "second" / "summary.json"));
  EXPECT_EQ(a["failure"]["detected"], b["failure"]["detected"]);
  EXPECT_NEAR(a["failure"]["normalised_displacement"].get<double>(),
              b["failure"]["normalised_displacement"].get<double>(), 1e-12);
  EXPECT_EQ(b["restarted_from"]["file"], (dir / "first" / "checkpoint.h5").string());
  fs::remove_all(dir);
}

class BadCheckpoint : public BadCheckpointFixture {
 protected:
  void SetUp() override {
    dir_ = freshScratch("badckpt");
    ASSERT_EQ(runLandslide("run " + kScene + " --quiet --out " + (dir_ / "good").string() +
                               " --set loading.mode=gravity --set time.end=0.05",
                           dir_)
                  .status,
              0);
    good_ = dir_ / "good" / "checkpoint.h5";
  }
};

TEST_F(BadCheckpoint, MissingFile) { expectRejected(restartFrom(dir_ / "nope.h5"), "no such checkpoint file"); }

TEST_F(BadCheckpoint, NotHdf5) {
  std::ofstream(dir_ / "text.h5") << "not a checkpoint\n";
  expectRejected(restartFrom(dir_ / "text.h5"), "not an HDF5 checkpoint");
}

TEST_F(BadCheckpoint, Truncated) { expectTruncatedCopyRejected(); }

TEST_F(BadCheckpoint, OtherFormatVersion) {
  auto c = landslide::io::readCheckpoint(good_);
  c.format_version = 99;
  landslide::io::writeCheckpoint(dir_ / "future.h5", c);
  expectRejected(restartFrom(dir_ / "future.h5"), "format version 99");
}

TEST_F(BadCheckpoint, SceneWithOtherParticles) {
  expectRejected(restartFrom(good_, " --set sph.spacing=0.4"), "particles");
}

}  // namespace
