// `landslide analyze` and the analysis a failed run gets: a slip surface through the toe region that
// bounds a mobilised mass on a failed slope, none on a stable one.
#include <gtest/gtest.h>
#include <unistd.h>

#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkXMLPolyDataReader.h>

#include <algorithm>
#include <nlohmann/json.hpp>

#include "CommandRunner.hpp"

using namespace landslide::testing;
namespace fs = std::filesystem;

namespace {

const std::string kScene = std::string(LANDSLIDE_SOURCE_DIR) + "/data/scenes/zienkiewicz_slope.yaml";

TEST(Analyze, FailedSlopeHasASlipSurfaceThroughTheToeBoundingTheMobilisedMass) {
  const fs::path dir = freshScratch("an_failed");
  const auto r = runLandslide("run " + kScene + " --quiet --out " + (dir / "run").string() + " --set material.cohesion=1500", dir);
  ASSERT_EQ(r.status, 0) << r.err;
  const auto summary = nlohmann::json::parse(readAll(dir / "run" / "summary.json"));
  ASSERT_TRUE(summary["failure"]["detected"].get<bool>());
  // The run did the coupling step itself ...
  ASSERT_TRUE(fs::exists(dir / "run" / "analysis" / "analysis.json"));
  const auto a = nlohmann::json::parse(readAll(dir / "run" / "analysis" / "analysis.json"));
  EXPECT_TRUE(a["slip_surface"]["found"].get<bool>());
  EXPECT_EQ(summary["mobilised_volume_m3"], a["mobilised_volume_m3"]);
  const double volume = a["mobilised_volume_m3"].get<double>();
  std::printf("c = 1.5 kPa: slip surface depth %.2f m, length %.2f m, mobilised %.1f m^3/m\n",
              a["slip_surface"]["max_depth_m"].get<double>(), a["slip_surface"]["length_m"].get<double>(), volume);
  // A slide of the face: more than a surface skin, less than the whole slope (250 m^3/m).
  EXPECT_GT(volume, 5.0);
  EXPECT_LT(volume, 150.0);
  EXPECT_GT(a["slip_surface"]["max_depth_m"].get<double>(), 1.0);
  for (const char* f : {"slip_surface.vtp", "mobilised_mass.vtp", "plastic_strain.vti", "deposit.vtp"})
    EXPECT_TRUE(fs::exists(dir / "run" / "analysis" / f)) << f;
  // The surface leaves the slope through the toe region (the toe is at x = 35 m, y = 0).
  vtkNew<vtkXMLPolyDataReader> reader;
  reader->SetFileName((dir / "run" / "analysis" / "slip_surface.vtp").c_str());
  reader->Update();
  vtkPolyData* line = reader->GetOutput();
  ASSERT_GT(line->GetNumberOfPoints(), 2);
  double toe[3] = {-1e9, 0, 0};
  for (vtkIdType i = 0; i < line->GetNumberOfPoints(); ++i) {
    double p[3];
    line->GetPoint(i, p);
    if (p[0] > toe[0]) std::copy(p, p + 3, toe);
  }
  EXPECT_NEAR(toe[0], 35.0, 4.0);
  EXPECT_LT(toe[1], 2.0);
  // ... and `analyze` gives the same numbers into another directory.
  const auto again = runLandslide("analyze " + (dir / "run").string() + " --out " + (dir / "again").string(), dir);
  ASSERT_EQ(again.status, 0) << again.err;
  const auto b = nlohmann::json::parse(readAll(dir / "again" / "analysis.json"));
  EXPECT_EQ(b["mobilised_volume_m3"], a["mobilised_volume_m3"]);
  EXPECT_GE(b["runout_distance_m"].get<double>(), 0.0);
  fs::remove_all(dir);
}

TEST(Analyze, StableSlopeHasNoSlipSurface) {
  const fs::path dir = freshScratch("an_stable");
  ASSERT_EQ(runLandslide("run " + kScene + " --quiet --out " + (dir / "run").string() + " --set material.cohesion=10000", dir)
                .status,
            0);
  EXPECT_FALSE(fs::exists(dir / "run" / "analysis")) << "a stable run needs no coupling step";
  const auto r = runLandslide("analyze " + (dir / "run").string(), dir);
  ASSERT_EQ(r.status, 0) << r.err;
  const auto a = nlohmann::json::parse(readAll(dir / "run" / "analysis" / "analysis.json"));
  EXPECT_FALSE(a["slip_surface"]["found"].get<bool>()) << "spurious slip surface on a stable slope";
  fs::remove_all(dir);
}

TEST(Analyze, NotARunDirectory) {
  const fs::path dir = freshScratch("an_bad");
  const auto r = runLandslide("analyze " + dir.string(), dir);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("no sph.pvd"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "analysis"));
  fs::remove_all(dir);
}

}  // namespace
