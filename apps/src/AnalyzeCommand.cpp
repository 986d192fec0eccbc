#include <cmath>
#include <iostream>

#include "Commands.hpp"
#include "RunAnalysis.hpp"
#include "Scene.hpp"
#include "SceneRunner.hpp"

namespace fs = std::filesystem;

namespace landslide::app {

namespace {

int analyzeDem(const AnalyzeOptions& o, const fs::path& run, const fs::path& out) {
  try {
    const auto a = analyzeDemRun(run, out, o.front_thickness);
    const auto& r = a["runout"];
    std::cout << "landslide analyze: DEM " << a["setup"].get<std::string>() << ", front at " << r["final_length_m"]
              << " m (deposit at least " << r["front_thickness_m"] << " m thick)";
    if (r.contains("normalised")) std::cout << ", (L - L0)/L0 = " << r["normalised"];
    std::cout << "\n  results: " << (out / "analysis.json").string() << "\n";
    if (r.value("reached_end_wall", false))
      std::cerr << "warning: the deposit reached the end wall: its run-out is only a lower bound\n";
  } catch (const SceneError& e) {
    std::cerr << "error: " << (run / "scene.yaml").string() << ": " << e.what() << "\nlandslide: nothing was written\n";
    return kExitBadInput;
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return kExitRunFailed;
  }
  return kExitOk;
}

}  // namespace

int analyzeCommand(const AnalyzeOptions& o) {
  const fs::path run = o.run;
  const bool sph = fs::exists(run / "sph.pvd"), dem = fs::exists(run / "dem.pvd");
  if (!sph && !dem) {
    std::cerr << "error: " << run.string()
              << " holds no landslide run (no sph.pvd or dem.pvd)\nlandslide: nothing was written\n";
    return kExitBadInput;
  }
  if (o.front_thickness && !(std::isfinite(*o.front_thickness) && *o.front_thickness >= 0.0)) {
    std::cerr << "error: --front-thickness " << *o.front_thickness
              << ": not allowed: a thickness in metres, >= 0\nlandslide: nothing was written\n";
    return kExitBadInput;
  }
  if (o.front_thickness && !dem) {
    std::cerr << "error: --front-thickness applies to a run with DEM grains (dem.pvd: a DEM set-up or a "
                 "landslide); "
              << run.string() << " is an SPH run without them\nlandslide: nothing was written\n";
    return kExitBadInput;
  }
  const fs::path out = o.out.empty() ? run / "analysis" : fs::path(o.out);
  if (refuseOutputDirectory(out, o.force)) return kExitBadInput;
  if (!sph) return analyzeDem(o, run, out);
  try {
    const auto a = analyzeRun(run, out, o.front_thickness);
    const auto& s = a["slip_surface"];
    std::cout << "landslide analyze: " << (s["found"].get<bool>() ? "slip surface found" : "no slip surface");
    if (s["found"].get<bool>())
      std::cout << " (max depth " << s["max_depth_m"] << " m, length " << s["length_m"] << " m), mobilised volume "
                << a["mobilised_volume_m3"] << " m^3";
    std::cout << "; run-out " << a["runout_distance_m"] << " m";
    if (a.contains("dem_deposit") && a["dem_deposit"].is_object() && a["dem_deposit"].contains("runout_distance_m"))
      std::cout << "; the grains' deposit runs out " << a["dem_deposit"]["runout_distance_m"] << " m beyond the slip "
                << "surface (deposit at least " << a["dem_deposit"]["front_thickness_m"] << " m thick)";
    std::cout << "\n  results: " << (out / "analysis.json").string() << "\n";
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return kExitRunFailed;
  }
  return kExitOk;
}

}  // namespace landslide::app
