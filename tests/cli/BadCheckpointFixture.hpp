#pragma once
// Shared by the SPH and DEM bad-checkpoint tests: a scratch directory with one good checkpoint (made by
// the derived fixture), restarts from it or from a damaged copy, and the refusal every bad one must get.
#include <gtest/gtest.h>

#include <fstream>

#include "CommandRunner.hpp"

namespace landslide::testing {

class BadCheckpointFixture : public ::testing::Test {
 protected:
  void TearDown() override { std::filesystem::remove_all(dir_); }
  CommandResult restartFrom(const std::filesystem::path& ckpt, const std::string& extra = "") {
    return runLandslide("run --restart " + ckpt.string() + " --quiet --out " + (dir_ / "out").string() + extra, dir_);
  }
  // Exit status 2, the message, and no output directory.
  void expectRejected(const CommandResult& r, const std::string& message) {
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_NE(r.err.find(message), std::string::npos) << r.err;
    EXPECT_FALSE(std::filesystem::exists(dir_ / "out"));
  }
  // The first half of the good checkpoint, as a write cut off by a full disk would leave it, must be
  // refused as truncated or unreadable.
  void expectTruncatedCopyRejected() {
    const std::string bytes = readAll(good_);
    std::ofstream(dir_ / "cut.h5", std::ios::binary) << bytes.substr(0, bytes.size() / 2);
    const auto r = restartFrom(dir_ / "cut.h5");
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_TRUE(r.err.find("truncated") != std::string::npos || r.err.find("cannot read") != std::string::npos)
        << r.err;
    EXPECT_FALSE(std::filesystem::exists(dir_ / "out"));
  }
  std::filesystem::path dir_, good_;
};

}  // namespace landslide::testing
