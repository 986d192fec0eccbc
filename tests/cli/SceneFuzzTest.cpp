// Fuzzing the scene parser: thousands of mutated scenes must be accepted or rejected with a message
// that names the key (or the YAML line) -- never a crash, a hang, or another exception. A sample also
// goes through the executable to check exit status 2.
#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <regex>

#include "../support/ResolveScene.hpp"
#include "../support/SceneMutator.hpp"
#include "CommandRunner.hpp"
#include "Scene.hpp"
#include "SceneSchema.hpp"

using namespace landslide::testing;
using landslide::app::Scene;
using landslide::app::SceneError;

namespace {

bool namesTheProblem(const std::string& m) {
  for (const auto& k : landslide::app::sceneKeys())
    if (m.find(k.path) != std::string::npos) return true;
  static const std::regex located(R"(fuzz\.yaml(:\d+)?: )");
  for (const char* s : {"unknown key '", "not valid YAML", "must be a mapping", "a key must be a plain name",
                        "is a section"})
    if (m.find(s) != std::string::npos && std::regex_search(m, located)) return true;
  return false;
}

// Mutates `scene_file` kScenes times; every scene is accepted (and resolves to solver settings) or is
// rejected with messages that name the problem.
void fuzzScene(const std::string& scene_file, std::uint32_t seed, int kScenes) {
  const std::string base = readAll(std::string(LANDSLIDE_SOURCE_DIR) + "/data/scenes/" + scene_file);
  SceneMutator mutator(seed);
  int accepted = 0, rejected = 0, crashed = 0;
  const auto t0 = std::chrono::steady_clock::now();
  const auto dir = freshScratch("fuzz");
  for (int i = 0; i < kScenes; ++i) {
    const std::string text = mutator.mutate(base);
    try {
      (void)resolveScene(text, "fuzz.yaml").toYaml();
      ++accepted;
    } catch (const SceneError& e) {
      ++rejected;
      ASSERT_FALSE(e.messages().empty());
      for (const auto& m : e.messages()) EXPECT_TRUE(namesTheProblem(m)) << "scene " << i << ": " << m;
      if (i % 60 == 0) {  // the executable says the same, with status 2, writing nothing
        std::ofstream(dir / "fuzz.yaml", std::ios::binary) << text;
        const auto r = runLandslide("run " + (dir / "fuzz.yaml").string() + " --quiet --out " + (dir / "o").string(), dir);
        EXPECT_EQ(r.status, 2) << "scene " << i << ": " << r.err;
        EXPECT_FALSE(std::filesystem::exists(dir / "o"));
      }
    } catch (const std::exception& e) {
      ++crashed;
      ADD_FAILURE() << "scene " << i << " threw " << e.what();
    }
  }
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("scene fuzz (%s): %d tried, %d rejected, %d accepted, %d crashed (%.1f s)\n", scene_file.c_str(),
              kScenes, rejected, accepted, crashed, secs);
  EXPECT_EQ(crashed, 0);
  EXPECT_GT(rejected, kScenes / 2);  // the mutations do reach the validator
  std::filesystem::remove_all(dir);
}

}  // namespace

TEST(SceneFuzz, MutatedScenesAreAcceptedOrRejectedByName) { fuzzScene("zienkiewicz_slope.yaml", 20261214, 3000); }

TEST(SceneFuzz, MutatedDemScenesAreAcceptedOrRejectedByName) { fuzzScene("dem_column_collapse.yaml", 5, 2000); }

namespace {

TEST(SceneFuzz, TooFineSpacingIsRefusedWithAnEstimate) {
  try {
    Scene::parse("sph:\n  spacing: 0.0005\n", "fuzz.yaml", {});
    FAIL() << "accepted";
  } catch (const SceneError& e) {
    const std::string m = e.messages().front();
    EXPECT_NE(m.find("sph.spacing"), std::string::npos) << m;
    EXPECT_NE(m.find("GiB of memory"), std::string::npos) << m;
  }
}

TEST(SceneFuzz, TooFineDemGrainsAreRefusedWithAnEstimate) {
  // 1 mm grains in a 2 m x 2 m x 0.5 m column: about 1.9e9 grains.
  try {
    Scene::parse("solver: dem\ncolumn:\n  width: 2\n  height: 2\n  floor_length: 4\ndem:\n  slice_thickness: 0.5\n"
                 "particles:\n  diameter: 0.001\n",
                 "fuzz.yaml", {});
    FAIL() << "accepted";
  } catch (const SceneError& e) {
    const std::string m = e.messages().front();
    EXPECT_NE(m.find("particles.diameter"), std::string::npos) << m;
    EXPECT_NE(m.find("GiB of memory"), std::string::npos) << m;
  }
}

}  // namespace
