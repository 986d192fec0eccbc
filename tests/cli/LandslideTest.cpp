// The whole landslide through `landslide run`: the reference slope at 3 kPa fails, is handed over to
// super-quadric grains and runs out (mass and momentum across the transition, the fill inside the
// region and within the DEM guard, the deposit against the paper's Figure 6), a stable slope ends
// after the failure phase with no DEM, the transition refuses grains too large for the region, and
// `landslide compare` holds on a rerun and fails when the grain friction moves the deposit.
// The grains here are twice the paper's size (0.5-1.0 m major axis, ~500 instead of ~2,000) to keep
// the suite within its time; the paper-size run is the quick start's and the benchmark's.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>

#include "CommandRunner.hpp"
#include "Scene.hpp"
#include "pipeline/GrainCalibrationPhase.hpp"

using namespace landslide::testing;
namespace fs = std::filesystem;

namespace {
const std::string kScene = "run " + std::string(LANDSLIDE_SOURCE_DIR) + "/data/scenes/zienkiewicz_landslide.yaml";
const std::string kCoarse = " --set transition.major_axis_min=0.5 --set transition.major_axis_max=1.0";

nlohmann::json summaryOf(const fs::path& dir) { return nlohmann::json::parse(readAll(dir / "summary.json")); }

}  // namespace

// One test, one base run: ctest runs each test in its own process, so a shared fixture would run the
// landslide once per test.
TEST(Landslide, CoarseGrainsFailRunOutConserveMassAndCompare) {
  const fs::path scratch = freshScratch("landslide");
  // Not --quiet: the progress and the closing report are part of what is tested (exit 0).
  const CommandResult base = runLandslide(kScene + " --out " + (scratch / "run").string() + kCoarse, scratch);
  ASSERT_EQ(base.status, 0) << base.err;
  {
    SCOPED_TRACE("FailsAndRunsOutThroughEveryPhase");
    const auto s = summaryOf(scratch / "run");
    EXPECT_EQ(s["status"], "failed");
    std::vector<std::string> names;
    for (const auto& p : s["phases"]) names.push_back(p["name"]);
    EXPECT_EQ(names, (std::vector<std::string>{"sph.gravity", "sph.failure", "transition", "dem.runout", "deposit"}));
    for (const char* f : {"sph.pvd", "dem.pvd", "walls.vtp", "landslide.py", "analysis/deposit_profile.csv",
                          "analysis/slip_surface.vtp"})
      EXPECT_TRUE(fs::exists(scratch / "run" / f)) << f;
    // One time axis: the DEM starts at the failure time.
    const double t_fail = s["failure"]["time_s"].get<double>();
    EXPECT_NEAR(s["phases"][3]["start_time_s"].get<double>(), t_fail, 1e-12);
    EXPECT_NE(readAll(scratch / "run" / "dem.pvd").find("timestep=\"" + std::to_string(t_fail).substr(0, 4)),
              std::string::npos);
  }
  {
    SCOPED_TRACE("MassIsCarriedAcrossTheTransitionAndTheFillStaysInside");
    const auto t = summaryOf(scratch / "run")["transition"];
    // SPH: the particle masses above the slip surface; DEM: bulk density x the region's volume.
    const double sph = t["sph_mobilised_mass_kg"].get<double>(), dem = t["dem_mass_kg"].get<double>();
    EXPECT_NEAR(dem / sph, 1.0, 0.02);
    EXPECT_EQ(t["grains_outside_region"].get<int>(), 0);
    EXPECT_LT(t["max_overlap_ratio"].get<double>(), 0.25);  // below the DEM guard (dem.max_overlap_ratio)
    EXPECT_GT(t["solid_fraction"].get<double>(), 0.9 * t["target_solid_fraction"].get<double>());
  }
  {
    SCOPED_TRACE("DepositAgainstThePapersFigure6");
    const auto s = summaryOf(scratch / "run");
    // Paper: the front at about 2 m/s just after the transition. (The fraction on the slip plane is
    // asserted with the paper's grains, LandslidePaper below; grains twice as large need not hold it.)
    const double fraction = s["deposit"]["fraction_on_slip_plane"].get<double>();
    EXPECT_GT(fraction, 0.0);
    EXPECT_LT(fraction, 1.0);
    // Energy: no grain can be faster than a frictionless fall from the crest to the floor (plus the
    // speed the SPH handed over), however big the grains.
    const double v = s["runout"]["front_speed_max_m_s"].get<double>();
    const double H = s["failure"]["slope_height_m"].get<double>();
    EXPECT_GE(v, 1.0);
    EXPECT_LE(v, std::sqrt(2.0 * 9.81 * H) + 1.0);
    EXPECT_TRUE(s["runout"]["at_rest"].get<bool>());
    EXPECT_GT(s["runout"]["distance_m"].get<double>(), 0.0);
  }
  {
    SCOPED_TRACE("AnalyzeReMeasuresTheGrainsDepositFront");
    // `analyze` measures the last DEM snapshot by the deposit's own rule (vtkLandslideDepositFront): the
    // run's front and run-out beyond the slip surface's lower exit, and a thicker front no further out.
    const auto s = summaryOf(scratch / "run");
    const fs::path an = scratch / "reanalysis", thick = scratch / "reanalysis_thick";
    ASSERT_EQ(runLandslide("analyze " + (scratch / "run").string() + " --out " + an.string(), scratch).status, 0);
    const auto d = nlohmann::json::parse(readAll(an / "analysis.json"))["dem_deposit"];
    ASSERT_TRUE(d.is_object()) << d.dump();
    EXPECT_NEAR(d["front_x_m"].get<double>(), s["runout"]["front_x_m"].get<double>(), 1e-9);
    EXPECT_NEAR(d["runout_distance_m"].get<double>(), s["runout"]["distance_m"].get<double>(), 1e-9);
    EXPECT_NEAR(d["front_thickness_m"].get<double>(), s["runout"]["front_thickness_m"].get<double>(), 1e-12);
    const auto r = runLandslide("analyze " + (scratch / "run").string() + " --out " + thick.string() +
                                    " --front-thickness 0.5", scratch);
    ASSERT_EQ(r.status, 0) << r.err;
    const auto dt = nlohmann::json::parse(readAll(thick / "analysis.json"))["dem_deposit"];
    EXPECT_NEAR(dt["front_thickness_m"].get<double>(), 0.5, 1e-12);
    EXPECT_LE(dt["front_x_m"].get<double>(), d["front_x_m"].get<double>());
    std::printf("deposit front %.3f m (at least %.3f m thick), %.3f m at least 0.5 m thick\n",
                d["front_x_m"].get<double>(), d["front_thickness_m"].get<double>(), dt["front_x_m"].get<double>());
  }
  {
    SCOPED_TRACE("CompareHoldsOnARerunAndFailsWhenTheFrictionMovesTheDeposit");
    const fs::path ref = scratch / "reference";
    ASSERT_EQ(runLandslide("compare " + (scratch / "run").string() + " " + ref.string() + " --make-reference",
                           scratch).status, 0);
    ASSERT_EQ(runLandslide(kScene + " --out " + (scratch / "rerun").string() + kCoarse + " --quiet", scratch).status, 0);
    const CommandResult same = runLandslide("compare " + (scratch / "rerun").string() + " " + ref.string(), scratch);
    EXPECT_EQ(same.status, 0) << same.out;
    ASSERT_EQ(runLandslide(kScene + " --out " + (scratch / "rough").string() + kCoarse +
                               " --set contact.wall_friction=0.6 --set contact.friction=0.6 --quiet",
                           scratch).status, 0);
    const CommandResult rough = runLandslide("compare " + (scratch / "rough").string() + " " + ref.string(), scratch);
    EXPECT_EQ(rough.status, 1) << rough.out;
    EXPECT_NE(rough.out.find("FAIL"), std::string::npos) << rough.out;
    EXPECT_NE(rough.out.find("fraction on slip plane"), std::string::npos);
    // Bad input: a directory that is no reference.
    EXPECT_EQ(runLandslide("compare " + (scratch / "rough").string() + " " + (scratch / "nothing").string(),
                           scratch).status, 2);
  }
  {
    SCOPED_TRACE("ARougherFailedSlipPlaneHoldsMoreOfTheMassOnIt");
    // The grains' friction on the slip plane alone (the ground beyond it and the grains keep theirs):
    // measured 0.46 of the mass left on the slip plane at 0.2 (the default, = contact.wall_friction),
    // 0.78 at 0.6.
    ASSERT_EQ(runLandslide(kScene + " --out " + (scratch / "rough_slip").string() + kCoarse +
                               " --set contact.slip_surface_friction=0.6 --quiet",
                           scratch).status, 0);
    const auto base = summaryOf(scratch / "run"), rough = summaryOf(scratch / "rough_slip");
    EXPECT_NEAR(rough["scene"]["contact"]["wall_friction"].get<double>(), 0.2, 1e-12);
    EXPECT_GT(rough["deposit"]["fraction_on_slip_plane"].get<double>(),
              base["deposit"]["fraction_on_slip_plane"].get<double>() + 0.1);
  }
  fs::remove_all(scratch);
}

// The default landslide exactly as the quick start runs it (the paper's grains, 0.25-0.50 m): the mass
// and momentum across the transition (the SPH velocity field interpolated at the grain centres carries
// the mobilised soil's momentum within 2%, before the uniform correction to the soil's mean velocity),
// the paper's Figure 6 (front about 2 m/s after the transition, about half the material left on the
// failed slip plane), and the deposit against the stored reference (data/reference/, made from this
// scene; its tolerances and how they were chosen are in its reference.json).
TEST(LandslidePaper, DefaultLandslideAgainstFigure6AndTheStoredReference) {
  const fs::path dir = freshScratch("landslide_paper");
  const CommandResult r = runLandslide(kScene + " --out " + (dir / "run").string() + " --quiet", dir);
  ASSERT_EQ(r.status, 0) << r.err;
  const auto s = summaryOf(dir / "run");
  const auto t = s["transition"];
  EXPECT_GT(t["grains"].get<int>(), 1000);
  EXPECT_NEAR(t["dem_mass_kg"].get<double>() / t["sph_mobilised_mass_kg"].get<double>(), 1.0, 0.02);
  EXPECT_NEAR(t["momentum_ratio_interpolated"].get<double>(), 1.0, 0.02);
  EXPECT_NEAR(t["momentum_ratio"].get<double>(), 1.0, 0.02);
  EXPECT_EQ(t["grains_outside_region"].get<int>(), 0);
  EXPECT_LT(t["max_overlap_ratio"].get<double>(), 0.25);
  // Figure 6: "approximately half the material remaining on the failed slip plane", the front at
  // "approximately 2 m/s".
  const double fraction = s["deposit"]["fraction_on_slip_plane"].get<double>();
  EXPECT_GE(fraction, 0.3);
  EXPECT_LE(fraction, 0.7);
  const double v = s["runout"]["front_speed_max_m_s"].get<double>();
  EXPECT_GE(v, 1.0);
  EXPECT_LE(v, 5.0);
  EXPECT_TRUE(s["runout"]["at_rest"].get<bool>());
  const CommandResult same = runLandslide("compare " + (dir / "run").string() + " " + std::string(LANDSLIDE_SOURCE_DIR) +
                                              "/data/reference/zienkiewicz_landslide",
                                          dir);
  EXPECT_EQ(same.status, 0) << same.out << same.err;
  fs::remove_all(dir);
}

TEST(LandslideStable, AStableSlopeEndsAfterTheFailurePhaseWithNoDem) {
  const fs::path dir = freshScratch("landslide_stable");
  const CommandResult r =
      runLandslide(kScene + " --out " + (dir / "run").string() + " --set material.cohesion=30000 --quiet", dir);
  ASSERT_EQ(r.status, 0) << r.err;
  const auto s = summaryOf(dir / "run");
  EXPECT_EQ(s["status"], "stable");
  EXPECT_FALSE(s.contains("transition"));
  EXPECT_EQ(s["phases"].size(), 2u);
  EXPECT_EQ(s["phases"][1]["name"], "sph.failure");
  EXPECT_FALSE(fs::exists(dir / "run" / "dem.pvd"));
  EXPECT_FALSE(fs::exists(dir / "run" / "dem"));
  fs::remove_all(dir);
}

TEST(LandslideStable, GrainsLargerThanTheMobilisedRegionGetAClearError) {
  const fs::path dir = freshScratch("landslide_big");
  const CommandResult r = runLandslide(kScene + " --out " + (dir / "run").string() +
                                           " --set transition.major_axis_min=12 --set transition.major_axis_max=12 --quiet",
                                       dir);
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_NE(r.err.find("transition"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("too"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "run" / "dem.pvd"));
  fs::remove_all(dir);
}

// The repose heap that transition.calibrate builds carries the landslide's contact model and every
// contact coefficient of its grains, whatever keys the schema has (a key left out would calibrate other
// grains than those that run out), but the keys of the landslide's own surfaces (the channel's sides, the
// slip surface), which follow the heap's wall friction there. Non-default values, so that a key the heap
// took from its own defaults shows.
TEST(LandslideCalibrate, ReposeHeapTakesEveryContactKeyOfTheLandslidesGrains) {
  using landslide::app::Scene;
  const Scene slope = Scene::load(std::string(LANDSLIDE_SOURCE_DIR) + "/data/scenes/zienkiewicz_landslide.yaml",
                                      {"contact.friction=0.37", "contact.rolling_friction=0.11",
                                       "contact.restitution=0.23", "contact.wall_friction=0.29",
                                       "contact.slip_surface_friction=0.07", "contact.reference_speed=3.5"});
  const Scene heap = Scene::parse(landslide::app::grainReposeScene(slope), "the repose heap", {});
  std::size_t compared = 0;
  for (const auto& [key, value] : slope.values()) {
    if (key.rfind("contact.", 0) != 0 || key == "contact.side_wall_friction" || key == "contact.slip_surface_friction")
      continue;
    EXPECT_EQ(heap.value(key), value) << key;
    ++compared;
  }
  EXPECT_GE(compared, 12u);
  // The surfaces' own keys follow the heap's wall friction, not the landslide's slip surface.
  EXPECT_NEAR(heap.number("contact.slip_surface_friction"), 0.29, 1e-15);
  EXPECT_NEAR(heap.number("contact.side_wall_friction"), 0.29, 1e-15);
}

// transition.calibrate: before the fill, the grains' friction is calibrated on a repose heap of the
// same grains to the soil's friction angle (20 deg), within 1 deg; the run-out runs with the keys found,
// and a second run takes them from the cache without a trial. Spheres of the coarse size on the
// smallest heap (six diameters), so that the test's ten-odd trials take about two minutes; such a
// small heap's angle scatters by several degrees from seed to seed (data/scenes/dem_repose.yaml), so
// what is asserted is the mechanism, not the calibrated friction's value.
TEST(LandslideCalibrate, GrainsAreCalibratedToTheFrictionAngleCachedAndUsedByTheRunout) {
  const fs::path dir = freshScratch("landslide_calibrate");
  ::setenv("LANDSLIDE_CACHE_DIR", (dir / "cache").string().c_str(), 1);
  const std::string sets = kCoarse +
                           " --set transition.calibrate=true --set transition.calibration_heap=6"
                           " --set transition.aspect_ratio_b_min=1 --set transition.aspect_ratio_b_max=1"
                           " --set transition.aspect_ratio_c_min=1 --set transition.aspect_ratio_c_max=1"
                           " --set runout.max_time=0.5 --set runout.output_interval=0.5 --quiet";
  const CommandResult first = runLandslide(kScene + " --out " + (dir / "first").string() + sets, dir);
  ASSERT_EQ(first.status, 0) << first.err;
  const CommandResult second = runLandslide(kScene + " --out " + (dir / "second").string() + sets, dir);
  ASSERT_EQ(second.status, 0) << second.err;
  const auto a = summaryOf(dir / "first"), b = summaryOf(dir / "second");
  std::vector<std::string> names;
  for (const auto& p : a["phases"]) names.push_back(p["name"]);
  EXPECT_EQ(names, (std::vector<std::string>{"sph.gravity", "sph.failure", "dem.calibrate", "transition", "dem.runout",
                                             "deposit"}));
  const auto& ca = a["grain_calibration"];
  std::printf("calibrated %s: angle of repose %.2f deg in %zu trials\n", ca["calibrated"].dump().c_str(),
              ca["angle_of_repose_deg"].get<double>(), ca["trials"].get<std::size_t>());
  EXPECT_FALSE(ca["cached"].get<bool>());
  EXPECT_TRUE(ca["within_tolerance"].get<bool>());
  EXPECT_NEAR(ca["target_repose_deg"].get<double>(), 20.0, 1e-12);
  EXPECT_NEAR(ca["angle_of_repose_deg"].get<double>(), 20.0, 1.0);
  EXPECT_GE(ca["trials"].get<std::size_t>(), 2u);
  // The run-out ran with the calibrated coefficients (the scene's are 0.2 and 0.05).
  const double mu = ca["calibrated"]["contact.friction"].get<double>();
  EXPECT_NEAR(a["dem"]["grain_friction"].get<double>(), mu, 1e-12);
  if (ca["calibrated"].contains("contact.rolling_friction"))
    EXPECT_NEAR(a["dem"]["grain_rolling_friction"].get<double>(),
                ca["calibrated"]["contact.rolling_friction"].get<double>(), 1e-12);
  // The cache entry: the heap's scene, every trial, the summary the run read.
  const fs::path entry = ca["dir"].get<std::string>();
  EXPECT_EQ(entry.parent_path().parent_path(), dir / "cache");
  for (const char* f : {"scene.yaml", "summary.json", "trials.csv", "calibrated.yaml", "trial-01/summary.json"})
    EXPECT_TRUE(fs::exists(entry / f)) << f;
  // The second run: the same keys from the cache, no trial run.
  const auto& cb = b["grain_calibration"];
  EXPECT_TRUE(cb["cached"].get<bool>());
  EXPECT_EQ(cb["calibrated"], ca["calibrated"]);
  EXPECT_EQ(cb["dir"], ca["dir"]);
  EXPECT_NEAR(b["dem"]["grain_friction"].get<double>(), mu, 1e-12);
  for (const auto& p : b["phases"])
    if (p["name"] == "dem.calibrate") EXPECT_LT(p["wall_time_s"].get<double>(), 1.0);
  ::unsetenv("LANDSLIDE_CACHE_DIR");
  fs::remove_all(dir);
}

// A landslide stopped in its SPH phase (time.end before the failure, so the detector decided "stable"
// at time.end) and restarted from that checkpoint with a later end re-decides, fails at the same time
// and hands over the same grains: the deposit, the DEM history and the last DEM snapshot are the
// unbroken run's, bit for bit. (A restart inside the DEM phase: the next test.)
TEST(LandslideRestart, RestartInTheSphPhaseRepeatsTheUnbrokenRunBitForBit) {
  const fs::path dir = freshScratch("landslide_restart");
  const std::string shortRun = kCoarse + " --set runout.max_time=1 --quiet";
  ASSERT_EQ(runLandslide(kScene + " --out " + (dir / "whole").string() + shortRun, dir).status, 0);
  ASSERT_EQ(runLandslide(kScene + " --out " + (dir / "first").string() + shortRun + " --set time.end=1.8", dir).status, 0);
  EXPECT_EQ(summaryOf(dir / "first")["status"], "stable");  // undecided at 1.8 s: stable by time.end
  const CommandResult second = runLandslide("run --restart " + (dir / "first" / "checkpoint.h5").string() +
                                                " --out " + (dir / "second").string() + " --set time.end=6 --quiet",
                                            dir);
  ASSERT_EQ(second.status, 0) << second.err;
  const auto whole = summaryOf(dir / "whole"), again = summaryOf(dir / "second");
  EXPECT_EQ(again["status"], "failed");
  EXPECT_EQ(again["failure"]["time_s"], whole["failure"]["time_s"]);  // bitwise: the same number
  EXPECT_EQ(again["transition"], whole["transition"]);
  EXPECT_EQ(again["runout"], whole["runout"]);
  EXPECT_EQ(again["deposit"], whole["deposit"]);
  for (const char* f : {"analysis/deposit_profile.csv", "dem_history.csv", "dem/000004.vtu"})
    EXPECT_EQ(readAll(dir / "second" / f), readAll(dir / "whole" / f)) << f;
}

// A landslide stopped inside its DEM phase (runout.max_time) and restarted from its one checkpoint
// (the SPH state at failure, the phases' record, the DEM grains, contacts, clock and counters) with a
// later runout.max_time goes on exactly: the run-out, the deposit, the DEM history and a DEM snapshot
// written after the restart are the unbroken run's, bit for bit. A checkpoint whose scene is turned
// into something that is not a landslide is refused before anything is written.
TEST(LandslideRestart, RestartInTheDemPhaseRepeatsTheUnbrokenRunBitForBit) {
  const fs::path dir = freshScratch("landslide_dem_restart");
  const std::string opts = kCoarse + " --quiet";
  ASSERT_EQ(runLandslide(kScene + " --out " + (dir / "whole").string() + opts + " --set runout.max_time=1", dir).status, 0);
  ASSERT_EQ(runLandslide(kScene + " --out " + (dir / "first").string() + opts + " --set runout.max_time=0.4", dir).status,
            0);
  const auto first = summaryOf(dir / "first");
  ASSERT_EQ(first["phases"][3]["name"], "dem.runout");
  EXPECT_EQ(first["phases"][3]["status"], "time_limit");
  const CommandResult second = runLandslide("run --restart " + (dir / "first" / "checkpoint.h5").string() + " --out " +
                                                (dir / "second").string() + " --set runout.max_time=1 --quiet",
                                            dir);
  ASSERT_EQ(second.status, 0) << second.err;
  const auto whole = summaryOf(dir / "whole"), again = summaryOf(dir / "second");
  EXPECT_EQ(again["status"], "failed");
  EXPECT_EQ(again["restarted_from"]["phase"], "dem.runout");
  EXPECT_EQ(again["transition"], whole["transition"]);
  EXPECT_EQ(again["runout"], whole["runout"]);
  EXPECT_EQ(again["deposit"], whole["deposit"]);
  EXPECT_EQ(again["phases"].size(), whole["phases"].size());
  EXPECT_FALSE(fs::exists(dir / "second" / "sph.pvd"));  // the SPH phases did not run again
  for (const char* f : {"analysis/deposit_profile.csv", "dem_history.csv", "dem/000003.vtu"})
    EXPECT_TRUE(readAll(dir / "second" / f) == readAll(dir / "whole" / f)) << f;

  // The checkpoint of a run restarted in its DEM phase resumes again (one format for all phases).
  const CommandResult third = runLandslide("run --restart " + (dir / "second" / "checkpoint.h5").string() + " --out " +
                                               (dir / "third").string() + " --set runout.max_time=1 --quiet",
                                           dir);
  EXPECT_EQ(third.status, 0) << third.err;
  EXPECT_EQ(summaryOf(dir / "third")["deposit"], whole["deposit"]);

  const CommandResult refused = runLandslide("run --restart " + (dir / "first" / "checkpoint.h5").string() + " --out " +
                                                 (dir / "refused").string() + " --set runout.method=none --quiet",
                                             dir);
  EXPECT_EQ(refused.status, 2) << refused.err;
  EXPECT_NE(refused.err.find("dem.runout"), std::string::npos) << refused.err;
  EXPECT_FALSE(fs::exists(dir / "refused"));
  fs::remove_all(dir);
}
