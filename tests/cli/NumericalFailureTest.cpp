// A run that breaks down numerically stops loudly, exits non-zero, and keeps the last good state.
#include <gtest/gtest.h>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include "CommandRunner.hpp"
#include "landslide/io/Checkpoint.hpp"

using namespace landslide::testing;
namespace fs = std::filesystem;

TEST(NumericalFailure, StopsWithWhatWhereWhenAndKeepsTheLastGoodState) {
  // E = 0.1 MPa cannot carry a 10 m slope: it collapses faster than the scheme can follow.
  const fs::path dir = freshScratch("numfail");
  const auto r = runLandslide("run " + std::string(LANDSLIDE_SOURCE_DIR) + "/data/scenes/zienkiewicz_slope.yaml --quiet --out " +
                                  (dir / "run").string() + " --set material.youngs_modulus=1e5",
                              dir);
  EXPECT_EQ(r.status, 1) << r.err;
  for (const char* what : {"at particle", "position", "step", "t = ", "last good state"})
    EXPECT_NE(r.err.find(what), std::string::npos) << what << " missing in: " << r.err;
  const auto summary = nlohmann::json::parse(readAll(dir / "run" / "summary.json"));
  EXPECT_EQ(summary["status"], "numerical_failure");
  const auto c = landslide::io::readCheckpoint(dir / "run" / "checkpoint.h5");
  ASSERT_TRUE(c.sph.has_value());
  for (const auto& x : c.sph->position) ASSERT_TRUE(x.allFinite());
  for (const auto& s : c.sph->stress) ASSERT_TRUE(s.allFinite());
  EXPECT_LT(c.sph->time, summary["simulated_time_s"].get<double>() + 1e-12);
  // The last good state continues: restarted with the same soft soil it breaks down again (exit 1);
  // with the cause changed (the reference soil's E = 200 MPa) it runs on from that state (exit 0).
  const auto again = runLandslide("run --restart " + (dir / "run" / "checkpoint.h5").string() + " --quiet --out " +
                                      (dir / "again").string() + " --set time.end=0.5",
                                  dir);
  EXPECT_EQ(again.status, 1) << "the same soft soil breaks down again";
  const auto stiffer = runLandslide("run --restart " + (dir / "run" / "checkpoint.h5").string() + " --quiet --out " +
                                        (dir / "stiffer").string() + " --set time.end=1.5 --set material.youngs_modulus=2e8",
                                    dir);
  ASSERT_EQ(stiffer.status, 0) << stiffer.err;
  const auto s2 = nlohmann::json::parse(readAll(dir / "stiffer" / "summary.json"));
  EXPECT_EQ(s2["status"], "completed");
  EXPECT_NEAR(s2["restarted_from"]["time_s"].get<double>(), c.sph->time, 1e-12);  // from the last good state
  EXPECT_GT(s2["simulated_time_s"].get<double>(), 1.5 - 1e-3);
  fs::remove_all(dir);
}
