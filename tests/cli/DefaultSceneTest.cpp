// The default scene runs end to end through the command line and writes results a user can open:
// readable VTU (opened here with VTK's reader), a PVD collection, history.csv and summary.json.
#include <gtest/gtest.h>
#include <unistd.h>
#include <vtkDataArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLUnstructuredGridReader.h>

#include <nlohmann/json.hpp>
#include <regex>

#include "CommandRunner.hpp"

using namespace landslide::testing;
namespace fs = std::filesystem;

namespace {

const std::string kScene = std::string(LANDSLIDE_SOURCE_DIR) + "/data/scenes/zienkiewicz_slope.yaml";

TEST(DefaultScene, RunsEndToEndAndWritesReadableResults) {
  const fs::path dir = freshScratch("default");
  const fs::path out = dir / "run";
  const auto r = runLandslide("run " + kScene + " --out " + out.string(), dir);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("sph.pvd"), std::string::npos) << "must say how to open the results";
  for (const char* progress : {"stage 'gravity'", "stage 'failure'", "steps/s", "ETA"})
    EXPECT_NE(r.err.find(progress), std::string::npos) << "progress on stderr: " << r.err;

  const auto summary = nlohmann::json::parse(readAll(out / "summary.json"));
  for (const char* key : {"version", "scene", "particles", "steps", "wall_time_s", "particle_steps_per_second",
                          "status", "failure"})
    EXPECT_TRUE(summary.contains(key)) << key;
  EXPECT_EQ(summary["status"], "completed");
  EXPECT_EQ(summary["scene"]["material"]["cohesion"], 3000.0);
  const auto soil = summary["particles"]["soil"].get<long>();
  EXPECT_GT(soil, 900);  // ~250 m^2 at 0.5 m spacing
  EXPECT_LT(soil, 1100);

  // The collection lists every snapshot; the last one opens with VTK and has the documented arrays.
  const std::string pvd = readAll(out / "sph.pvd");
  std::regex file_re("file=\"([^\"]+)\"");
  std::vector<std::string> files;
  for (auto it = std::sregex_iterator(pvd.begin(), pvd.end(), file_re); it != std::sregex_iterator(); ++it)
    files.push_back((*it)[1]);
  ASSERT_GE(files.size(), 3u);
  for (const auto& f : files) EXPECT_TRUE(fs::exists(out / f)) << f;

  vtkNew<vtkXMLUnstructuredGridReader> reader;
  reader->SetFileName((out / files.back()).string().c_str());
  reader->Update();
  vtkUnstructuredGrid* grid = reader->GetOutput();
  ASSERT_EQ(grid->GetNumberOfPoints(), soil);
  auto* pd = grid->GetPointData();
  const std::pair<const char*, int> arrays[] = {{"velocity", 3}, {"displacement", 3}, {"stress", 6},
                                                {"pressure", 1}, {"density", 1},      {"mass", 1},
                                                {"plastic_strain", 1}, {"plastic_strain_rate", 1},
                                                {"von_mises_plastic_strain", 1}};
  for (const auto& [name, comps] : arrays) {
    vtkDataArray* a = pd->GetArray(name);
    ASSERT_NE(a, nullptr) << name;
    EXPECT_EQ(a->GetNumberOfComponents(), comps) << name;
  }
  // Mass in the file is the soil's: rho * area per metre of width.
  double mass = 0.0;
  for (vtkIdType i = 0; i < grid->GetNumberOfPoints(); ++i) mass += pd->GetArray("mass")->GetTuple1(i);
  EXPECT_NEAR(mass, 2038.0 * 0.25 * soil, 1e-6 * mass);
  // Geostatic pressure at depth is compressive (positive), bounded by rho g H at the base.
  double pmax = 0.0;
  for (vtkIdType i = 0; i < grid->GetNumberOfPoints(); ++i) pmax = std::max(pmax, pd->GetArray("pressure")->GetTuple1(i));
  EXPECT_GT(pmax, 0.5 * 2038 * 9.81 * 10 * (1 + 2 * 0.25 / 0.75) / 3);
  EXPECT_LT(pmax, 1.2 * 2038 * 9.81 * 10);

  const std::string csv = readAll(out / "history.csv");
  EXPECT_EQ(csv.substr(0, csv.find('\n')).rfind("time_s,stage,mean_displacement_m", 0), 0u);
  for (const char* col : {"mean_speed_m_s", "kinetic_energy_j", "normalised_displacement"})
    EXPECT_NE(csv.find(col), std::string::npos) << col;
  fs::remove_all(dir);
}

TEST(DefaultScene, CheckPrintsTheResolvedSceneWhichChecksAgain) {
  const fs::path dir = freshScratch("check");
  const auto r = runLandslide("check " + kScene + " --set material.cohesion=1234.5 --set \"geometry.surface=[[0,8],[20,8],[36,0],[50,0]]\"", dir);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("cohesion: 1234.5"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("[[0, 8], [20, 8], [36, 0], [50, 0]]"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("smoothing_ratio: 1.3"), std::string::npos) << "defaults are filled in";
  EXPECT_NE(r.out.find("dilatancy_angle: 20"), std::string::npos) << "beta = alpha by default";
  std::ofstream(dir / "resolved.yaml") << r.out;
  const auto again = runLandslide("check " + (dir / "resolved.yaml").string(), dir);
  EXPECT_EQ(again.status, 0) << again.err;
  EXPECT_EQ(again.out, r.out);
  fs::remove_all(dir);
}

TEST(DefaultScene, VersionAndHelp) {
  const fs::path dir = freshScratch("help");
  const auto v = runLandslide("--version", dir);
  EXPECT_EQ(v.status, 0);
  EXPECT_NE(v.out.find(LANDSLIDE_VERSION_STRING), std::string::npos) << v.out;
  const auto h = runLandslide("--help", dir);
  EXPECT_EQ(h.status, 0);
  for (const char* sub : {"run", "check"}) EXPECT_NE(h.out.find(sub), std::string::npos) << h.out;
  const auto hr = runLandslide("run --help", dir);
  EXPECT_EQ(hr.status, 0);
  for (const char* opt : {"--out", "--set", "--threads", "--force", "--quiet"})
    EXPECT_NE(hr.out.find(opt), std::string::npos) << opt << ": " << hr.out;
}

TEST(DefaultScene, ForceReplacesAnEarlierRunOfTheSameDirectory) {
  const fs::path dir = freshScratch("force");
  const fs::path out = dir / "run";
  const std::string base = "run " + kScene + " --quiet --out " + out.string() +
                           " --set time.end=0.3 --set loading.mode=gravity --set output.interval=0.1";
  ASSERT_EQ(runLandslide(base, dir).status, 0);
  std::ofstream(out / "notes.txt") << "mine\n";
  ASSERT_EQ(runLandslide(base + " --set time.end=0.15 --force", dir).status, 0);
  EXPECT_EQ(readAll(out / "notes.txt"), "mine\n") << "--force removes only the run's own files";
  const auto summary = nlohmann::json::parse(readAll(out / "summary.json"));
  EXPECT_NEAR(summary["simulated_time_s"].get<double>(), 0.15, 0.01);
  fs::remove_all(dir);
}

}  // namespace
