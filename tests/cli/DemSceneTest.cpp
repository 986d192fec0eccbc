// DEM scenes through `landslide run`: column collapse (run-out and deposit in summary.json, readable
// VTU with orientation and shape arrays), the repose heap (angle against friction), packing, an incline
// on an STL mesh, bad DEM input, and the DEM guard stopping a run while keeping the last good state.
#include <gtest/gtest.h>
#include <vtkCell.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkIdList.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLPolyDataWriter.h>
#include <vtkXMLUnstructuredGridReader.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstring>
#include <map>
#include <set>
#include <fstream>
#include <nlohmann/json.hpp>

#include "CommandRunner.hpp"

using namespace landslide::testing;
namespace fs = std::filesystem;

namespace {
const std::string kScenes = std::string(LANDSLIDE_SOURCE_DIR) + "/data/scenes/";

fs::path lastVtu(const fs::path& dir) {
  fs::path last;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().extension() == ".vtu" && (last.empty() || e.path() > last)) last = e.path();
  return last;
}

// A binary STL strip: the plane through the origin at angle theta, normal (sin, cos, 0).
void writeInclineStl(const fs::path& path, double theta_deg) {
  const double th = theta_deg * M_PI / 180;
  const float down[3] = {float(std::cos(th)), float(-std::sin(th)), 0.f};
  std::vector<std::array<float, 9>> tris;
  for (int k = -2; k < 40; ++k)
    for (int side = 0; side < 2; ++side) {
      const float s0 = 0.01f * k, s1 = 0.01f * (k + 1), z0 = -0.05f, z1 = 0.05f;
      auto P = [&](float s, float z) { return std::array<float, 3>{s * down[0], s * down[1], z}; };
      const auto a = P(s0, z0), b = P(s1, z0), c = P(s1, z1), d = P(s0, z1);
      const auto& second = side ? c : b;  // triangles (a, b, c) and (a, c, d)
      const auto& third = side ? d : c;
      tris.push_back({a[0], a[1], a[2], second[0], second[1], second[2], third[0], third[1], third[2]});
    }
  std::ofstream f(path, std::ios::binary);
  char header[80] = "landslide test incline";
  f.write(header, 80);
  const std::uint32_t n = tris.size();
  f.write(reinterpret_cast<const char*>(&n), 4);
  for (const auto& t : tris) {
    const float normal[3] = {0, 0, 0};
    f.write(reinterpret_cast<const char*>(normal), 12);
    f.write(reinterpret_cast<const char*>(t.data()), 36);
    const std::uint16_t attr = 0;
    f.write(reinterpret_cast<const char*>(&attr), 2);
  }
}
}  // namespace

namespace {
// The column-collapse scene run into `out` with the --set options `sets`.
CommandResult runColumn(const fs::path& dir, const fs::path& out, const std::string& sets) {
  return runLandslide("run " + kScenes + "dem_column_collapse.yaml --out " + out.string() + " " + sets, dir);
}
}  // namespace

TEST(DemScene, ColumnCollapseWritesRunoutDepositAndReadableSnapshots) {
  const fs::path dir = freshScratch("dem_column");
  const fs::path out = dir / "run";
  // Aspect ratio 0.5 (L0 = 0.1 m, H0 = 0.05 m), about 190 spheres.
  const auto r = runColumn(dir, out, "--set column.height=0.05 --set output.interval=0.2");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("dem.pvd"), std::string::npos);
  const auto s = nlohmann::json::parse(readAll(out / "summary.json"));
  ASSERT_TRUE(s.contains("runout") && s.contains("deposit")) << s.dump(2);
  const auto& ro = s["runout"];
  EXPECT_NEAR(ro["initial_length_m"].get<double>(), 0.1, 1e-12);
  const double L = ro["final_length_m"].get<double>(), n = ro["normalised"].get<double>();
  EXPECT_NEAR(n, (L - 0.1) / 0.1, 1e-12);
  EXPECT_FALSE(ro["reached_end_wall"].get<bool>());
  EXPECT_TRUE(s["settle"]["rest_reached"].get<bool>());
  EXPECT_TRUE(s["release"]["rest_reached"].get<bool>());
  // The set-up ran as its phase list, each phase on the one time axis after the one before.
  ASSERT_EQ(s["phases"].size(), 3u) << s["phases"].dump();
  const char* names[] = {"dem.settle", "dem.release", "dem.runout"};
  for (int k = 0; k < 3; ++k) EXPECT_EQ(s["phases"][k]["name"], names[k]);
  EXPECT_EQ(s["phases"][2]["status"], "at_rest");
  EXPECT_NEAR(s["phases"][1]["start_time_s"].get<double>(), s["phases"][0]["end_time_s"].get<double>(), 1e-12);
  EXPECT_NEAR(s["phases"][2]["start_time_s"].get<double>(), s["release"]["time_s"].get<double>(), 1e-12);
  EXPECT_LT(s["phases"][2]["particles"].get<long>(), s["phases"][0]["particles"].get<long>());  // trimmed to H0
  const double a = s["deposit"]["aspect_ratio"].get<double>();
  EXPECT_NEAR(a, 0.5, 0.05);  // trimmed to H0 within a grain
  // The deposit is lower than the column and ran out beyond the gate.
  EXPECT_LT(s["deposit"]["final_height_m"].get<double>(), s["deposit"]["initial_height_m"].get<double>());
  EXPECT_GT(n, 0.0);
  EXPECT_NEAR(s["references"]["lube_2005_normalised_runout"].get<double>(), 1.2 * a, 1e-12);
  std::printf("a = %.3f: normalised run-out %.3f (Lube et al. 2005: %.3f)\n", a, n, 1.2 * a);
  // The front's thinnest bin: a quarter diameter by default, runout.front_thickness where thicker. The
  // same run (same seed, bitwise the same deposit) measured with a front half a diameter thick ends no
  // further out.
  EXPECT_NEAR(ro["front_thickness_m"].get<double>(), 0.25 * 0.01, 1e-12);
  const auto rt = runColumn(dir, dir / "thick",
                            "--set column.height=0.05 --set output.interval=0.2 --set runout.front_thickness=0.005");
  ASSERT_EQ(rt.status, 0) << rt.err;
  const auto st = nlohmann::json::parse(readAll(dir / "thick" / "summary.json"));
  EXPECT_NEAR(st["runout"]["front_thickness_m"].get<double>(), 0.005, 1e-12);
  EXPECT_EQ(st["particles"]["count"], s["particles"]["count"]);
  EXPECT_NEAR(st["deposit"]["final_height_m"].get<double>(), s["deposit"]["final_height_m"].get<double>(), 1e-12);
  EXPECT_LE(st["runout"]["final_length_m"].get<double>(), L);
  std::printf("front half a diameter thick: normalised run-out %.3f\n", st["runout"]["normalised"].get<double>());
  // `landslide analyze` re-measures the finished run from its snapshots (vtkLandslideDepositFront over the
  // solver's rule): with the run's own thickness it gives the summary's run-out, and with 0.005 m that of
  // the second run, so a front thickness can be chosen after the run.
  for (const auto& [thickness, summary] : {std::pair{std::string(), &s}, std::pair{std::string("0.005"), &st}}) {
    const fs::path an = dir / ("analysis" + thickness);
    const auto ra = runLandslide("analyze " + out.string() + " --out " + an.string() +
                                     (thickness.empty() ? "" : " --front-thickness " + thickness),
                                 dir);
    ASSERT_EQ(ra.status, 0) << ra.err;
    const auto ja = nlohmann::json::parse(readAll(an / "analysis.json"));
    EXPECT_EQ(ja["setup"], "column_collapse");
    for (const char* key : {"final_length_m", "normalised", "front_thickness_m", "initial_length_m"})
      EXPECT_NEAR(ja["runout"][key].get<double>(), (*summary)["runout"][key].get<double>(), 1e-12) << key << " " << thickness;
    EXPECT_EQ(ja["runout"]["reached_end_wall"], (*summary)["runout"]["reached_end_wall"]);
    EXPECT_EQ(ja["deposit"]["detached_particles"], (*summary)["deposit"]["detached_particles"]);
    EXPECT_NEAR(ja["deposit"]["final_height_m"].get<double>(), (*summary)["deposit"]["final_height_m"].get<double>(), 1e-12);
    EXPECT_EQ(ja["front_over_time"].size(), (*summary)["snapshots"].get<std::size_t>());
  }
  for (const char* bad : {"-0.001", "nan"}) {
    const auto rb = runLandslide("analyze " + out.string() + " --out " + (dir / "bad").string() + " --front-thickness " + bad, dir);
    EXPECT_EQ(rb.status, 2) << bad;
    EXPECT_NE(rb.err.find("--front-thickness"), std::string::npos) << rb.err;
    EXPECT_NE(rb.err.find(">= 0"), std::string::npos) << rb.err;
    EXPECT_FALSE(fs::exists(dir / "bad")) << bad;
  }
  // A run missing a snapshot fails to analyse (exit 1) and leaves no half-written analysis.
  fs::rename(out / "dem" / "000000.vtu", dir / "000000.vtu");
  const auto rm = runLandslide("analyze " + out.string() + " --out " + (dir / "partial").string(), dir);
  EXPECT_EQ(rm.status, 1) << rm.err;
  EXPECT_NE(rm.err.find("missing snapshot"), std::string::npos) << rm.err;
  EXPECT_FALSE(fs::exists(dir / "partial"));
  fs::rename(dir / "000000.vtu", out / "dem" / "000000.vtu");

  // A taller column runs out further relative to its length, as both planar laws say (the comparison
  // of magnitudes over a = 0.5, 1, 2 for spheres and super-quadrics is bench/column_collapse_sweep.sh).
  const auto r1 = runLandslide("run " + kScenes + "dem_column_collapse.yaml --out " + (dir / "a1").string() +
                                   " --set output.interval=1",
                               dir);
  ASSERT_EQ(r1.status, 0) << r1.err;
  const auto s1 = nlohmann::json::parse(readAll(dir / "a1" / "summary.json"));
  EXPECT_NEAR(s1["deposit"]["aspect_ratio"].get<double>(), 1.0, 0.05);
  EXPECT_GT(s1["runout"]["normalised"].get<double>(), n);
  std::printf("a = %.3f: normalised run-out %.3f\n", s1["deposit"]["aspect_ratio"].get<double>(),
              s1["runout"]["normalised"].get<double>());

  vtkNew<vtkXMLUnstructuredGridReader> reader;
  reader->SetFileName(lastVtu(out / "dem").c_str());
  reader->Update();
  vtkUnstructuredGrid* g = reader->GetOutput();
  EXPECT_EQ(g->GetNumberOfPoints(), s["particles"]["count"].get<long>());  // no grain lost
  auto* pd = g->GetPointData();
  const std::pair<const char*, int> arrays[] = {{"velocity", 3},  {"angular_velocity", 3}, {"orientation", 4},
                                                {"semi_axes", 3}, {"blockiness", 1},       {"shape_tensor", 9},
                                                {"equivalent_diameter", 1}};
  for (const auto& [name, comps] : arrays) {
    ASSERT_NE(pd->GetArray(name), nullptr) << name;
    EXPECT_EQ(pd->GetArray(name)->GetNumberOfComponents(), comps) << name;
  }
  // What the deposit-front filter reads in ParaView without being told.
  for (const char* name : {"slice_thickness_m", "grain_size_m"}) ASSERT_NE(g->GetFieldData()->GetArray(name), nullptr) << name;
  EXPECT_NEAR(g->GetFieldData()->GetArray("grain_size_m")->GetTuple1(0), 0.01, 1e-12);
  // Grains rest on the floor: the lowest centre is about a radius up.
  double ymin = 1e9;
  for (vtkIdType i = 0; i < g->GetNumberOfPoints(); ++i) ymin = std::min(ymin, g->GetPoint(i)[1]);
  EXPECT_GT(ymin, 0.4 * 0.009);
  EXPECT_LT(ymin, 0.0055 * 1.1);
}

// A channel instead of a periodic slice (dem.slice_sides: walls): side walls with their own friction, as
// in the laboratory. The grains stay between the walls (within the overlap bound) and the side walls'
// friction defaults to the grain-wall one. Before the broad phase searched both z cells of a slice two
// cells thick, such a column broke down while settling.
TEST(DemScene, ChannelSideWallsHoldTheGrainsBetweenThem) {
  const fs::path dir = freshScratch("dem_channel");
  const fs::path out = dir / "run";
  const auto r = runColumn(dir, out, "--set column.height=0.05 --set output.interval=1 --set dem.slice_sides=walls");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto s = nlohmann::json::parse(readAll(out / "summary.json"));
  EXPECT_EQ(s["status"], "completed");
  EXPECT_NEAR(s["scene"]["contact"]["side_wall_friction"].get<double>(), s["scene"]["contact"]["wall_friction"].get<double>(), 1e-12);
  EXPECT_GT(s["runout"]["normalised"].get<double>(), 0.0);
  vtkNew<vtkXMLUnstructuredGridReader> reader;
  reader->SetFileName(lastVtu(out / "dem").c_str());
  reader->Update();
  vtkUnstructuredGrid* g = reader->GetOutput();
  ASSERT_EQ(g->GetNumberOfPoints(), s["particles"]["count"].get<long>());
  auto* d = g->GetPointData()->GetArray("equivalent_diameter");
  const double W = 0.04;
  for (vtkIdType i = 0; i < g->GetNumberOfPoints(); ++i) {
    const double z = g->GetPoint(i)[2], r = 0.5 * d->GetTuple1(i);
    EXPECT_GT(z - r, -0.25 * r) << "grain " << i << " through the front side wall";
    EXPECT_LT(z + r, W + 0.25 * r) << "grain " << i << " through the back side wall";
  }
}

// Without column.floor_length the floor is sized from the column (twice the planar law's run-out beyond
// the gate, plus ten grains): a tall column's deposit then ends on the floor, not at the end wall, where a
// fixed 0.6 m floor had made the run-out of a 0.2 m column the floor's length at a = 0.75 and 1.5 alike.
TEST(DemScene, DefaultFloorIsSizedFromTheColumnAndTheDepositEndsOnIt) {
  const fs::path dir = freshScratch("dem_floor");
  const fs::path out = dir / "run";
  const double L0 = 0.0667, H0 = 0.1, a = H0 / L0;  // a = 1.5, about 240 spheres
  const auto r = runColumn(dir, out, "--set column.floor_length=0 --set column.width=0.0667 --set output.interval=1");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto s = nlohmann::json::parse(readAll(out / "summary.json"));
  const auto& ro = s["runout"];
  // Lube et al. (2005): (L - L0)/L0 = 1.2 a; the largest grain radius 0.0055 m (d 1 cm + 10%).
  EXPECT_NEAR(ro["floor_length_m"].get<double>(), L0 * (1.0 + 2.0 * 1.2 * a) + 20.0 * 0.0055, 1e-9);
  EXPECT_FALSE(ro["reached_end_wall"].get<bool>());
  EXPECT_LT(ro["final_length_m"].get<double>(), ro["floor_length_m"].get<double>() - 0.02);
  std::printf("a = %.2f: run-out %.3f on a %.3f m floor (Lube %.3f)\n", a, ro["normalised"].get<double>(),
              ro["floor_length_m"].get<double>(), 1.2 * a);
}

// A column whose deposit is stopped by the end wall says so: its run-out is only a lower bound.
TEST(DemScene, DepositStoppedByTheEndWallIsFlaggedAndWarned) {
  const fs::path dir = freshScratch("dem_end_wall");
  // L0 = H0 = 0.1 m on a 0.16 m floor: the collapse of an a = 1 column runs out ~2 L0 in the open.
  const auto r = runLandslide("run " + kScenes + "dem_column_collapse.yaml --out " + (dir / "run").string() +
                                  " --set column.floor_length=0.16 --set output.interval=1",
                              dir);
  ASSERT_EQ(r.status, 0) << r.err;
  const auto s = nlohmann::json::parse(readAll(dir / "run" / "summary.json"));
  EXPECT_TRUE(s["runout"]["reached_end_wall"].get<bool>()) << s["runout"].dump();
  EXPECT_NE(s.value("warning", "").find("lower bound"), std::string::npos);
  EXPECT_NE(r.err.find("warning: the deposit reached the end wall"), std::string::npos) << r.err;
  // Re-measured afterwards, it says so too.
  const auto ra = runLandslide("analyze " + (dir / "run").string(), dir);
  ASSERT_EQ(ra.status, 0) << ra.err;
  EXPECT_NE(ra.err.find("warning: the deposit reached the end wall"), std::string::npos) << ra.err;
  const auto a = nlohmann::json::parse(readAll(dir / "run" / "analysis" / "analysis.json"));
  EXPECT_TRUE(a["runout"]["reached_end_wall"].get<bool>());
}

TEST(DemScene, PackedSpheresReachARandomPackingSolidFraction) {
  const fs::path dir = freshScratch("dem_packing");
  const auto r = runLandslide("run " + kScenes + "dem_packing.yaml --out " + (dir / "run").string(), dir);
  ASSERT_EQ(r.status, 0) << r.err;
  const auto s = nlohmann::json::parse(readAll(dir / "run" / "summary.json"));
  const double phi = s["packing"]["solid_fraction"].get<double>();
  // Frictional monodisperse-like spheres: between random loose (0.55) and random close (0.64) packing.
  EXPECT_GT(phi, 0.55);
  EXPECT_LT(phi, 0.645);
  std::printf("packing solid fraction %.3f\n", phi);
}

TEST(DemScene, SphereRollsDownAnStlInclineAtFiveSeventhsGSinTheta) {
  const fs::path dir = freshScratch("dem_incline");
  writeInclineStl(dir / "incline.stl", 20.0);
  const auto r = runLandslide("run " + kScenes + "dem_incline.yaml --out " + (dir / "run").string() +
                                  " --set walls.mesh=" + (dir / "incline.stl").string(),
                              dir);
  ASSERT_EQ(r.status, 0) << r.err;
  const auto s = nlohmann::json::parse(readAll(dir / "run" / "summary.json"));
  const auto& in = s["incline"];
  EXPECT_EQ(in["sphere_expected_regime"], "rolling");
  EXPECT_NEAR(in["mean_acceleration_m_s2"].get<double>() / in["sphere_rolling_acceleration_m_s2"].get<double>(), 1.0,
              0.02);
}

TEST(DemScene, SphereRollsDownAVtkPolydataInclineAsDownTheStlOne) {
  const fs::path dir = freshScratch("dem_incline_vtp");
  // The same 20 degree strip as quads in VTK XML polydata.
  const double th = 20.0 * M_PI / 180;
  vtkNew<vtkPoints> pts;
  vtkNew<vtkCellArray> quads;
  for (int k = -2; k <= 40; ++k) {
    const double s = 0.01 * k;
    pts->InsertNextPoint(s * std::cos(th), -s * std::sin(th), -0.05);
    pts->InsertNextPoint(s * std::cos(th), -s * std::sin(th), 0.05);
    if (k > -2) {
      const vtkIdType b = 2 * (k + 2);
      const vtkIdType q[4] = {b - 2, b, b + 1, b - 1};
      quads->InsertNextCell(4, q);
    }
  }
  vtkNew<vtkPolyData> poly;
  poly->SetPoints(pts);
  poly->SetPolys(quads);
  vtkNew<vtkXMLPolyDataWriter> w;
  w->SetFileName((dir / "incline.vtp").c_str());
  w->SetInputData(poly);
  ASSERT_EQ(w->Write(), 1);
  const auto r = runLandslide("run " + kScenes + "dem_incline.yaml --out " + (dir / "run").string() +
                                  " --set walls.mesh=" + (dir / "incline.vtp").string(),
                              dir);
  ASSERT_EQ(r.status, 0) << r.err;
  const auto s = nlohmann::json::parse(readAll(dir / "run" / "summary.json"));
  EXPECT_NEAR(s["incline"]["mean_acceleration_m_s2"].get<double>() /
                  s["incline"]["sphere_rolling_acceleration_m_s2"].get<double>(),
              1.0, 0.02);
}

TEST(DemScene, BadDemInputIsRefusedNamingTheKeyAndWritesNothing) {
  const fs::path dir = freshScratch("dem_bad");
  {
    std::ofstream f(dir / "broken.stl");
    f << "solid x\n facet normal 0 0 1\n outer loop\n vertex 0 0\n";
  }
  {
    // A binary STL cut short (header says 10 triangles, holds 1), and a foreign file.
    std::ofstream f(dir / "truncated.stl", std::ios::binary);
    std::string header(80, ' ');
    f << header;
    const std::uint32_t n = 10;
    f.write(reinterpret_cast<const char*>(&n), 4);
    f << std::string(50, '\0');
    std::ofstream(dir / "picture.vtp") << "\x89PNG not a mesh";
  }
  const std::pair<std::string, std::string> cases[] = {
      {"--set dem.slice_thickness=0.01", "dem.slice_thickness"},
      {"--set walls.mesh=missing.stl", "walls.mesh"},
      {"--set walls.mesh=" + (dir / "broken.stl").string(), "walls.mesh"},
      {"--set walls.mesh=" + (dir / "truncated.stl").string(), "walls.mesh"},
      {"--set walls.mesh=" + (dir / "picture.vtp").string(), "walls.mesh"},
      {"--set particles.blockiness=1.5", "particles.blockiness"},
      {"--set contact.normal=hooke", "contact.normal"},
      {"--set column.floor_length=0.12", "column.floor_length"},
  };
  for (const auto& [set, key] : cases) {
    const fs::path out = dir / "out";
    const auto r = runLandslide("run " + kScenes + "dem_column_collapse.yaml --out " + out.string() + " " + set, dir);
    EXPECT_EQ(r.status, 2) << set;
    EXPECT_NE(r.err.find(key), std::string::npos) << set << ": " << r.err;
    EXPECT_FALSE(fs::exists(out)) << set;
  }
}

TEST(DemScene, GuardStopsARunAndKeepsTheLastGoodSnapshot) {
  const fs::path dir = freshScratch("dem_guard");
  const fs::path out = dir / "run";
  // An overlap bound no contact can meet: the guard must trip at the first collision.
  const auto r = runLandslide("run " + kScenes + "dem_column_collapse.yaml --out " + out.string() +
                                  " --set dem.max_overlap_ratio=1e-6 --set output.interval=0.01",
                              dir);
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_NE(r.err.find("overlap"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("step"), std::string::npos) << r.err;
  const auto s = nlohmann::json::parse(readAll(out / "summary.json"));
  EXPECT_EQ(s["status"], "numerical_failure");
  EXPECT_FALSE(lastVtu(out / "dem").empty());
}

// The repose set-up: a column drained into a heap by a slowly lifted gate. The measured angle rises
// clearly with the grains' friction (rolling resistance 0.1; measured at this size: mu 0.5 20.2-22.8 deg
// over seeds and builds, mu 0.2 13.8-15.6, mu 0.1 3.3), lies in the broad range of DEM spheres with rolling resistance and of glass beads
// (15-35 deg; Zhou et al. 2002, Powder Technol. 125: 45-54), and the heap's interior is packed between
// random loose and random close packing. Not asserted: two seeds within 1.5 deg (the goal). One
// heap's angle scatters with its packing: at this size (~380 grains) by several degrees; on the
// scene's 2,500-grain heap five seeds gave 23.1-25.9 deg, sd 1.3 (bench/repose_reproducibility.py), so
// two single heaps may still differ by more; `calibrate --seeds N` averages N heaps.
TEST(DemScene, ReposeAngleRisesWithFrictionAndTheHeapIsRandomlyPacked) {
  const fs::path dir = freshScratch("dem_repose");
  auto run = [&](const std::string& name, const std::string& sets) {
    const auto r = runLandslide("run " + kScenes + "dem_repose.yaml --out " + (dir / name).string() +
                                    " --set column.width=0.08 --set column.height=0.16 --set output.interval=1 " + sets,
                                dir);
    EXPECT_EQ(r.status, 0) << r.err;
    const auto s = nlohmann::json::parse(readAll(dir / name / "summary.json"));
    EXPECT_TRUE(s.contains("repose")) << s.dump(2);
    std::printf("%s: angle of repose %.2f deg, solid fraction %.3f, %d surface columns fitted (rms %.4f m), %ld grains\n",
                name.c_str(), s["repose"]["angle_deg"].get<double>(), s["repose"]["solid_fraction"].get<double>(),
                s["repose"]["fit_columns"].get<int>(), s["repose"]["fit_rms_m"].get<double>(),
                s["particles"]["count"].get<long>());
    EXPECT_FALSE(s["repose"]["reached_end_wall"].get<bool>());
    // The gate is taken away once the column has drained below it, well before it would clear the
    // column's first height (0.16 m + 2 d at the gate's speed), and the heap then comes to rest.
    for (const auto& ph : s["phases"]) {
      if (ph["name"] == "dem.lift") {
        EXPECT_EQ(ph["status"], "completed");
        const double full = (0.16 + 2 * 0.01) / s["repose"]["gate_speed_m_s"].get<double>();
        EXPECT_LT(ph["end_time_s"].get<double>() - ph["start_time_s"].get<double>(), 0.9 * full);
      }
      if (ph["name"] == "dem.runout") EXPECT_EQ(ph["status"], "at_rest");
    }
    return s["repose"];
  };
  const auto rough = run("mu05", ""), slick = run("mu01", "--set contact.friction=0.1 --set contact.wall_friction=0.1");
  const double t = rough["angle_deg"].get<double>();
  EXPECT_GT(t, 15.0);
  EXPECT_LT(t, 35.0);
  EXPECT_LT(slick["angle_deg"].get<double>(), t - 4.0);
  for (const auto& s : {rough, slick}) {
    EXPECT_GT(s["solid_fraction"].get<double>(), 0.5);
    EXPECT_LT(s["solid_fraction"].get<double>(), 0.645);
  }
}

namespace {
std::size_t countDataSets(const fs::path& pvd) {
  const std::string text = readAll(pvd);
  std::size_t n = 0;
  for (std::size_t at = text.find("<DataSet"); at != std::string::npos; at = text.find("<DataSet", at + 1)) ++n;
  return n;
}
}  // namespace

// The paper's grain shapes through the command line: a super-quadric column collapse (aspect ratios
// 0.8 and 0.7, blockiness 4) with `output.dem_shapes`, whose tessellated surfaces must lie on the
// shapes and poses that dem.vtu gives for the same grains: |x/a|^n + |y/b|^n + |z/c|^n = 1 in the
// grain's frame.
TEST(DemScene, SuperQuadricColumnWritesSurfacesOnTheGrainsShapesAndPoses) {
  const fs::path dir = freshScratch("dem_sq");
  const fs::path out = dir / "run";
  const auto r = runLandslide("run " + kScenes + "dem_column_collapse.yaml --out " + out.string() +
                                  " --set column.height=0.05 --set output.interval=0.5 --set particles.shape=superquadric"
                                  " --set particles.aspect_ratio_b=0.8 --set particles.aspect_ratio_c=0.7"
                                  " --set particles.blockiness=4 --set output.dem_shapes=true",
                              dir);
  ASSERT_EQ(r.status, 0) << r.err;
  const auto s = nlohmann::json::parse(readAll(out / "summary.json"));
  EXPECT_TRUE(s["release"]["rest_reached"].get<bool>());
  EXPECT_GT(s["runout"]["normalised"].get<double>(), 0.0);
  ASSERT_TRUE(fs::exists(out / "dem_shapes.pvd"));
  EXPECT_EQ(countDataSets(out / "dem_shapes.pvd"), countDataSets(out / "dem.pvd"));
  EXPECT_GT(countDataSets(out / "dem.pvd"), 2u);

  vtkNew<vtkXMLUnstructuredGridReader> grains;
  grains->SetFileName(lastVtu(out / "dem").c_str());
  grains->Update();
  vtkNew<vtkXMLUnstructuredGridReader> shapes;
  shapes->SetFileName(lastVtu(out / "dem_shapes").c_str());
  shapes->Update();
  vtkUnstructuredGrid* g = grains->GetOutput();
  vtkUnstructuredGrid* sh = shapes->GetOutput();
  const vtkIdType n = g->GetNumberOfPoints();
  ASSERT_GT(n, 50);
  EXPECT_EQ(n, s["particles"]["count"].get<long>());
  auto* axes = g->GetPointData()->GetArray("semi_axes");
  auto* block = g->GetPointData()->GetArray("blockiness");
  auto* quat = g->GetPointData()->GetArray("orientation");
  auto* ids = g->GetPointData()->GetArray("id");
  std::map<long, vtkIdType> row;
  for (vtkIdType i = 0; i < n; ++i) {
    row[static_cast<long>(ids->GetTuple1(i))] = i;
    const double* a = axes->GetTuple3(i);
    EXPECT_NEAR(a[1] / a[0], 0.8, 1e-9);
    EXPECT_NEAR(a[2] / a[0], 0.7, 1e-9);
    EXPECT_NEAR(block->GetTuple1(i), 4.0, 1e-12);
  }
  auto* cell_ids = sh->GetCellData()->GetArray("id");
  ASSERT_NE(cell_ids, nullptr);
  EXPECT_EQ(sh->GetNumberOfCells() % n, 0);  // the same tessellation for every grain
  double worst = 0.0;
  std::set<long> seen;
  for (vtkIdType c = 0; c < sh->GetNumberOfCells(); ++c) {
    const long id = static_cast<long>(cell_ids->GetTuple1(c));
    ASSERT_TRUE(row.count(id)) << "surface of an unknown grain " << id;
    seen.insert(id);
    const vtkIdType i = row[id];
    double q[4], a[3], centre[3];
    quat->GetTuple(i, q);
    axes->GetTuple(i, a);
    g->GetPoint(i, centre);
    const Eigen::Quaterniond Q(q[0], q[1], q[2], q[3]);
    vtkIdList* pts = sh->GetCell(c)->GetPointIds();
    for (vtkIdType k = 0; k < pts->GetNumberOfIds(); ++k) {
      double x[3];
      sh->GetPoint(pts->GetId(k), x);
      const Eigen::Vector3d body = Q.conjugate() * (Eigen::Vector3d(x[0], x[1], x[2]) - Eigen::Vector3d(centre));
      double F = 0.0;
      for (int d = 0; d < 3; ++d) F += std::pow(std::abs(body[d] / a[d]), 4.0);
      worst = std::max(worst, std::abs(F - 1.0));
    }
  }
  std::printf("%lld super-quadric grains, %lld surface cells; worst |F - 1| on the written surfaces %.2g\n",
              static_cast<long long>(n), static_cast<long long>(sh->GetNumberOfCells()), worst);
  EXPECT_EQ(static_cast<vtkIdType>(seen.size()), n);  // every grain has its surface
  EXPECT_LT(worst, 1e-6);
  fs::remove_all(dir);
}

// `landslide calibrate`: the grain friction that gives the repose heap a target angle, within 1 deg,
// written as a scene fragment, with every trial in summary.json and trials.csv.
TEST(Calibrate, GrainFrictionForATargetAngleOfReposeWithinOneDegree) {
  const fs::path dir = freshScratch("calibrate");
  const auto r = runLandslide("calibrate " + kScenes + "dem_repose.yaml --target-repose 15 --out " + (dir / "cal").string() +
                                  " --set column.width=0.08 --set column.height=0.16 --set output.interval=1",
                              dir);
  ASSERT_EQ(r.status, 0) << r.err;
  const auto s = nlohmann::json::parse(readAll(dir / "cal" / "summary.json"));
  std::printf("%s\n", s["trials"].dump().c_str());
  EXPECT_NEAR(s["target_repose_deg"].get<double>(), 15.0, 1e-12);
  EXPECT_NEAR(s["angle_of_repose_deg"].get<double>(), 15.0, 1.0);
  EXPECT_TRUE(s["within_tolerance"].get<bool>());
  EXPECT_TRUE(s["seed_scatter_deg"].is_null());  // one heap a trial: its scatter is not measured
  EXPECT_GT(s["solid_fraction"].get<double>(), 0.5);
  const double mu = s["calibrated"]["contact.friction"].get<double>();
  EXPECT_GT(mu, 0.05);
  EXPECT_LT(mu, 1.0);
  // The two ends bracket the target: the angle rises with friction.
  const auto& t = s["trials"];
  ASSERT_GE(t.size(), 3u);
  EXPECT_LT(t[0]["angle_deg"].get<double>(), 15.0);
  EXPECT_GT(t[1]["angle_deg"].get<double>(), 15.0);
  // The calibrated trial's own run reports that angle, and the fragment holds that friction.
  bool found = false;
  for (const auto& trial : t)
    if (std::abs(trial["value"].get<double>() - mu) < 1e-12) {
      found = true;
      const auto run = nlohmann::json::parse(readAll(fs::path(trial["dir"].get<std::string>()) / "summary.json"));
      EXPECT_NEAR(run["repose"]["angle_deg"].get<double>(), s["angle_of_repose_deg"].get<double>(), 1e-12);
    }
  EXPECT_TRUE(found);
  const std::string fragment = readAll(dir / "cal" / "calibrated.yaml");
  EXPECT_NE(fragment.find("contact:\n  friction: "), std::string::npos) << fragment;
  EXPECT_NEAR(std::stod(fragment.substr(fragment.find("friction: ") + 10)), mu, 1e-5 * mu);
  // The heap's overrides go with the keys found: they belong to those grains.
  EXPECT_EQ(s["sets"], nlohmann::json({"column.width=0.08", "column.height=0.16", "output.interval=1"}));
  EXPECT_NE(fragment.find("# for the grains of the heap calibrated with: --set column.width=0.08"), std::string::npos)
      << fragment;
  EXPECT_TRUE(fs::exists(dir / "cal" / "trials.csv"));
  fs::remove_all(dir);
}

TEST(Calibrate, ANonReposeSceneOrAnImpossibleAngleIsRefusedAndWritesNothing) {
  const fs::path dir = freshScratch("calibrate_bad");
  const auto a = runLandslide("calibrate " + kScenes + "dem_packing.yaml --target-repose 25 --out " + (dir / "a").string(), dir);
  EXPECT_EQ(a.status, 2);
  EXPECT_NE(a.err.find("dem.setup = 'packing'"), std::string::npos) << a.err;
  EXPECT_FALSE(fs::exists(dir / "a"));
  const auto b = runLandslide("calibrate " + kScenes + "dem_repose.yaml --target-repose 75 --out " + (dir / "b").string(), dir);
  EXPECT_EQ(b.status, 2);
  EXPECT_NE(b.err.find("--target-repose 75"), std::string::npos) << b.err;
  EXPECT_FALSE(fs::exists(dir / "b"));
  const auto c = runLandslide("calibrate " + kScenes + "dem_repose.yaml --target-repose 25 --seeds 0 --out " + (dir / "c").string(), dir);
  EXPECT_EQ(c.status, 2);
  EXPECT_NE(c.err.find("--seeds 0"), std::string::npos) << c.err;
  EXPECT_NE(c.err.find("allowed: 1 to 64"), std::string::npos) << c.err;
  EXPECT_FALSE(fs::exists(dir / "c"));
  const auto d = runLandslide("calibrate " + kScenes + "dem_repose.yaml --target-repose 25 --search contact.density --out " +
                                  (dir / "d").string(), dir);
  EXPECT_EQ(d.status, 2);
  EXPECT_NE(d.err.find("--search contact.density"), std::string::npos) << d.err;
  EXPECT_NE(d.err.find("allowed: contact.friction, contact.rolling_friction"), std::string::npos) << d.err;
  EXPECT_FALSE(fs::exists(dir / "d"));
  const auto e = runLandslide("calibrate " + kScenes + "dem_repose.yaml --target-repose 4 --out " + (dir / "e").string(), dir);
  EXPECT_EQ(e.status, 2);  // outside (5, 60) deg
  EXPECT_NE(e.err.find("allowed: 5 < angle < 60"), std::string::npos) << e.err;
  EXPECT_FALSE(fs::exists(dir / "e"));
  fs::remove_all(dir);
}
