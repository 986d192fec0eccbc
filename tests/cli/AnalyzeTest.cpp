// `landslide analyze` and the analysis a failed run gets: a slip surface through the toe region that
// bounds a mobilised mass on a failed slope, none on a stable one.
#include <gtest/gtest.h>
#include <unistd.h>

#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkXMLPolyDataReader.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <nlohmann/json.hpp>
#include <vector>

#include "CommandRunner.hpp"
#include "landslide/geomech/LimitEquilibrium.hpp"

using namespace landslide::testing;
namespace fs = std::filesystem;

namespace {

const std::string kScene = std::string(LANDSLIDE_SOURCE_DIR) + "/data/scenes/zienkiewicz_slope.yaml";

// The reference slope as the limit-equilibrium code sees it.
landslide::SlopeGeometry referenceGeometry() {
  landslide::SlopeGeometry g;
  g.surface = {{0, 10}, {15, 10}, {35, 0}, {50, 0}};
  g.base = 0.0;
  return g;
}

// Where a circle enters the soil at the crest (its first crossing of the ground surface from the left)
// and where its lower arc leaves it on the toe side (the first of: meeting the ground again, or meeting
// the fixed base, beyond which the slip surface runs along the base to the toe).
struct CircleExits {
  double crest_x, toe_x;
};
CircleExits exitsOf(const landslide::SlipCircle& c, const landslide::SlopeGeometry& g) {
  auto inside = [&](double x) {
    const double y = g.surfaceHeight(x);
    return (x - c.xc) * (x - c.xc) + (y - c.yc) * (y - c.yc) < c.radius * c.radius;
  };
  CircleExits e{NAN, NAN};
  const double dx = 1e-3;
  for (double x = g.xMin(); x <= g.xMax(); x += dx)
    if (inside(x)) {
      e.crest_x = x;
      break;
    }
  double ground_exit = g.xMax();
  for (double x = e.crest_x; x <= g.xMax(); x += dx)
    if (!inside(x)) {
      ground_exit = x;
      break;
    }
  const double h = c.yc - g.base;  // lower arc meets y = base at xc - sqrt(R^2 - h^2)
  const double base_meet = h < c.radius ? c.xc - std::sqrt(c.radius * c.radius - h * h) : ground_exit;
  e.toe_x = std::min(ground_exit, base_meet);
  return e;
}

std::vector<std::array<double, 3>> slipSurfacePoints(const fs::path& vtp) {
  vtkNew<vtkXMLPolyDataReader> reader;
  reader->SetFileName(vtp.c_str());
  reader->Update();
  std::vector<std::array<double, 3>> pts(static_cast<std::size_t>(reader->GetOutput()->GetNumberOfPoints()));
  for (std::size_t i = 0; i < pts.size(); ++i) reader->GetOutput()->GetPoint(static_cast<vtkIdType>(i), pts[i].data());
  return pts;
}

// The SPH slip surface of a failed run (the band of highest plastic shear strain rate, method step 4)
// against Bishop's critical circle for the same slope and cohesion, an independent, classical answer.
// Tolerances, with spacing s = 0.5 m: the band is a few smoothing lengths (h = 1.3 s) wide and its
// centre line is found to within about a spacing, so the mean distance of the SPH surface from
// Bishop's circle must be below one spacing and its crest exit within three. On the toe side the
// circle meets the fixed base at a grazing angle (about 10 deg), so a tenth of a spacing in depth moves
// the meeting point by half a spacing: three spacings there too.
void expectOnBishopsCircle(const fs::path& run_dir, double cohesion) {
  const double spacing = 0.5;
  const landslide::SlopeGeometry g = referenceGeometry();
  const landslide::CriticalCircle bishop =
      landslide::findCriticalCircle(g, landslide::SoilStrength{2038.0 * 9.81, cohesion, 20.0});
  const CircleExits be = exitsOf(bishop.circle, g);
  const auto pts = slipSurfacePoints(run_dir / "analysis" / "slip_surface.vtp");
  ASSERT_GT(pts.size(), 10u);
  double mean = 0.0, worst = 0.0, crest = 1e9, toe = -1e9;
  for (const auto& p : pts) {
    const double d = std::abs(std::hypot(p[0] - bishop.circle.xc, p[1] - bishop.circle.yc) - bishop.circle.radius);
    mean += d / static_cast<double>(pts.size());
    worst = std::max(worst, d);
    crest = std::min(crest, p[0]);
    toe = std::max(toe, p[0]);
  }
  std::printf("c = %.0f Pa: Bishop F %.3f, circle (%.2f, %.2f) R %.2f; SPH slip surface from Bishop's circle: mean "
              "%.2f m, max %.2f m; crest exit SPH %.2f / Bishop %.2f m; toe-side exit SPH %.2f / Bishop %.2f m\n",
              cohesion, bishop.factor_of_safety, bishop.circle.xc, bishop.circle.yc, bishop.circle.radius, mean, worst,
              crest, be.crest_x, toe, be.toe_x);
  EXPECT_LT(bishop.factor_of_safety, 1.0) << "the run failed: Bishop should find F < 1 too";
  EXPECT_LT(mean, spacing);
  EXPECT_NEAR(crest, be.crest_x, 3.0 * spacing);
  EXPECT_NEAR(toe, be.toe_x, 3.0 * spacing);
}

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
  expectOnBishopsCircle(dir / "run", 1500.0);
  // ... and `analyze` gives the same numbers into another directory.
  const auto again = runLandslide("analyze " + (dir / "run").string() + " --out " + (dir / "again").string(), dir);
  ASSERT_EQ(again.status, 0) << again.err;
  const auto b = nlohmann::json::parse(readAll(dir / "again" / "analysis.json"));
  EXPECT_EQ(b["mobilised_volume_m3"], a["mobilised_volume_m3"]);
  EXPECT_GE(b["runout_distance_m"].get<double>(), 0.0);
  fs::remove_all(dir);
}

TEST(Analyze, SlipSurfaceJustBelowTheCriticalCohesionLiesOnBishopsCriticalCircle) {
  // 3 kPa: just below the critical cohesion at 0.5 m (3.55 kPa), where Bishop's F is 0.998.
  const fs::path dir = freshScratch("an_bishop");
  const auto r = runLandslide("run " + kScene + " --quiet --out " + (dir / "run").string() + " --set material.cohesion=3000", dir);
  ASSERT_EQ(r.status, 0) << r.err;
  const auto summary = nlohmann::json::parse(readAll(dir / "run" / "summary.json"));
  ASSERT_TRUE(summary["failure"]["detected"].get<bool>());
  expectOnBishopsCircle(dir / "run", 3000.0);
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
  // The front thickness is the DEM deposit rule's: asked of an SPH run without grains, it is refused,
  // nothing written.
  const auto ft = runLandslide("analyze " + (dir / "run").string() + " --front-thickness 0.002 --out " +
                                   (dir / "ft").string(), dir);
  EXPECT_EQ(ft.status, 2);
  EXPECT_NE(ft.err.find("--front-thickness applies to a run with DEM grains"), std::string::npos) << ft.err;
  EXPECT_FALSE(fs::exists(dir / "ft"));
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
