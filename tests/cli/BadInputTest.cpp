// Bad input: each class of error gets a message naming the key, its line, the value and what is
// allowed, exit status 2, and nothing written.
#include <gtest/gtest.h>
#include <unistd.h>

#include "CommandRunner.hpp"

using namespace landslide::testing;
namespace fs = std::filesystem;

namespace {

struct BadCase {
  std::string name;
  std::string yaml;                   // scene text
  std::string set;                    // extra --set arguments
  std::vector<std::string> expected;  // substrings the message must contain
  friend void PrintTo(const BadCase& c, std::ostream* os) { *os << c.name; }
};

const std::string kGood =
    "dimension: 2\n"
    "geometry:\n"
    "  surface: [[0, 10], [15, 10], [35, 0], [50, 0]]\n"
    "  base: 0\n"
    "material:\n"
    "  cohesion: 3000\n"
    "  poisson_ratio: 0.25\n"
    "sph:\n"
    "  spacing: 0.5\n";

std::string replace(std::string s, const std::string& from, const std::string& to) {
  const auto pos = s.find(from);
  if (pos == std::string::npos) throw std::logic_error("fixture text not found: " + from);
  return s.replace(pos, from.size(), to);
}

class BadInput : public ::testing::TestWithParam<BadCase> {};

TEST_P(BadInput, RejectedWithExitStatus2AndNothingWritten) {
  const BadCase& c = GetParam();
  const fs::path dir = freshScratch(c.name);
  const fs::path scene = dir / "scene.yaml";
  std::ofstream(scene) << c.yaml;
  const fs::path out = dir / "results";
  const auto r = runLandslide("run " + scene.string() + " --out " + out.string() + " --quiet " + c.set, dir);
  EXPECT_EQ(r.status, 2) << r.err;
  for (const auto& e : c.expected) EXPECT_NE(r.err.find(e), std::string::npos) << "missing '" << e << "' in: " << r.err;
  EXPECT_FALSE(fs::exists(out)) << "output directory was created";
  // `check` rejects the same scene the same way.
  const auto chk = runLandslide("check " + scene.string() + " " + c.set, dir);
  EXPECT_EQ(chk.status, 2);
  fs::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(
    Classes, BadInput,
    ::testing::Values(
        BadCase{"unknown_key", replace(kGood, "  cohesion: 3000", "  cohesoin: 3000"), "",
                {"material.cohesoin", ":6", "did you mean 'material.cohesion'"}},
        BadCase{"key_in_wrong_section", replace(kGood, "  spacing: 0.5", "  cohesion: 0.5"), "",
                {"sph.cohesion", ":9", "did you mean 'material.cohesion'"}},
        BadCase{"wrong_type", replace(kGood, "cohesion: 3000", "cohesion: soft"), "",
                {"material.cohesion", "'soft'", ":6", "not a finite number", "allowed"}},
        BadCase{"negative_spacing", replace(kGood, "spacing: 0.5", "spacing: -0.5"), "",
                {"sph.spacing", "'-0.5'", ":9", "out of range", "> 0"}},
        BadCase{"poisson_above_half", replace(kGood, "poisson_ratio: 0.25", "poisson_ratio: 0.5"), "",
                {"material.poisson_ratio", "'0.5'", ":7", "(-1, 0.5)"}},
        BadCase{"poisson_below_minus_one", replace(kGood, "poisson_ratio: 0.25", "poisson_ratio: -1.2"), "",
                {"material.poisson_ratio", "'-1.2'", "(-1, 0.5)"}},
        BadCase{"friction_90", kGood, "--set material.friction_angle=90",
                {"material.friction_angle", "'90'", "--set", "[0, 90)"}},
        BadCase{"friction_negative", replace(kGood, "  cohesion: 3000", "  friction_angle: -5"), "",
                {"material.friction_angle", "'-5'", ":6", "[0, 90)"}},
        BadCase{"nan_value", replace(kGood, "cohesion: 3000", "cohesion: .nan"), "",
                {"material.cohesion", "not a finite number"}},
        BadCase{"surface_not_left_to_right", replace(kGood, "[[0, 10], [15, 10]", "[[0, 10], [-5, 10]"), "",
                {"geometry.surface", ":3", "left to right"}},
        BadCase{"surface_below_base", replace(kGood, "base: 0", "base: 2"), "",
                {"geometry.surface", "dips below geometry.base"}},
        BadCase{"surface_one_point", replace(kGood, "[[0, 10], [15, 10], [35, 0], [50, 0]]", "[[0, 10]]"), "",
                {"geometry.surface", "at least two points"}},
        BadCase{"broken_yaml", replace(kGood, "  base: 0", "  base: [0"), "", {"not valid YAML", "scene.yaml:"}},
        BadCase{"not_a_mapping", "- 1\n- 2\n", "", {"must be a mapping"}},
        BadCase{"empty_file", "", "", {"empty document"}},
        BadCase{"unknown_set_key", kGood, "--set material.cohesio=1", {"material.cohesio", "did you mean"}},
        BadCase{"set_without_value", kGood, "--set material.cohesion", {"expected KEY=VALUE"}},
        BadCase{"wrong_choice", replace(kGood, "dimension: 2", "dimension: 4"), "",
                {"dimension", "'4'", ":1", "one of: 2, 3"}},
        BadCase{"unknown_kernel", kGood, "--set sph.kernel=gaussian", {"sph.kernel", "wendland_c2"}},
        BadCase{"cfl_above_limit", kGood, "--set time.cfl=1.5", {"time.cfl", "'1.5'", "(0, 1]"}},
        BadCase{"slice_too_thin", kGood, "--set dimension=3 --set geometry.width=1",
                {"geometry.width", "narrower than twice"}}),
    [](const auto& info) { return info.param.name; });

TEST(BadInputFiles, MissingSceneFile) {
  const fs::path dir = freshScratch("missing");
  const auto r = runLandslide("run " + (dir / "nope.yaml").string() + " --out " + (dir / "o").string(), dir);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("cannot read the scene file"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "o"));
}

TEST(BadInputFiles, ExistingOutputDirectoryIsNotTouchedWithoutForce) {
  const fs::path dir = freshScratch("exists");
  const fs::path out = dir / "previous";
  fs::create_directories(out);
  std::ofstream(out / "summary.json") << "{\"earlier\": true}\n";
  const auto r = runLandslide("run " + std::string(LANDSLIDE_SOURCE_DIR) + "/data/scenes/zienkiewicz_slope.yaml --out " +
                                  out.string(),
                              dir);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("already exists"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("--force"), std::string::npos) << r.err;
  EXPECT_EQ(readAll(out / "summary.json"), "{\"earlier\": true}\n");
}

TEST(BadInputFiles, OutputDirectoryThatCannotBeCreated) {
  // Below a regular file (root may write anywhere, so permissions alone cannot make this case).
  const fs::path dir = freshScratch("outfile");
  std::ofstream(dir / "plain") << "x\n";
  const auto r = runLandslide("run " + std::string(LANDSLIDE_SOURCE_DIR) + "/data/scenes/zienkiewicz_slope.yaml --out " +
                                  (dir / "plain" / "run").string(),
                              dir);
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find("cannot be created"), std::string::npos) << r.err;
  EXPECT_EQ(readAll(dir / "plain"), "x\n");
}

TEST(BadInputFiles, SceneThatIsADirectoryOrUnreadable) {
  const fs::path dir = freshScratch("scenedir");
  const auto r = runLandslide("check " + dir.string(), dir);
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find("cannot read"), std::string::npos) << r.err;
}

TEST(BadInputFiles, UnknownOptionExits2) {
  const fs::path dir = freshScratch("option");
  const auto r = runLandslide("run --bogus", dir);
  EXPECT_EQ(r.status, 2);
}

}  // namespace
