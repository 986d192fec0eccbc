#include <omp.h>

#include <filesystem>
#include <iostream>

#include "Commands.hpp"
#include "DemScene.hpp"
#include "DemSceneRunner.hpp"
#include "SceneRunner.hpp"
#include "pipeline/LandslidePipeline.hpp"
#include "landslide/io/Checkpoint.hpp"

namespace fs = std::filesystem;

namespace landslide::app {

int runCommand(const RunOptions& o) {
  if (o.threads < 0) {
    std::cerr << "error: --threads " << o.threads << " is not allowed; allowed: an integer >= 1\n";
    return kExitBadInput;
  }
  if (o.scene.empty() == o.restart.empty()) {
    std::cerr << "error: give either a scene file or --restart CHECKPOINT\n";
    return kExitBadInput;
  }
  std::optional<Scene> scene;
  RunSetup setup;
  setup.quiet = o.quiet;
  try {
    if (!o.restart.empty()) {
      RestartInput in = loadRestart(o.restart, o.sets);
      scene = std::move(in.scene);
      setup.restart = std::move(in.state);
      setup.dem_restart = std::move(in.dem_state);
      setup.pipeline_restart = std::move(in.pipeline);
      setup.restart_file = o.restart;
      setup.scene_file = o.restart;
      if (isDemScene(*scene)) preflightDemScene(*scene, o.restart);
    } else {
      scene = Scene::load(o.scene, o.sets);
      setup.scene_file = o.scene;
      if (isDemScene(*scene)) preflightDemScene(*scene, o.scene);
    }
  } catch (const SceneError& e) {
    printSceneErrors(e.messages());
    return kExitBadInput;
  } catch (const io::CheckpointError& e) {
    std::cerr << "error: --restart " << e.what() << "\nlandslide: nothing was written\n";
    return kExitBadInput;
  }
  const fs::path dir = o.out;
  if (refuseOutputDirectory(dir, o.force)) return kExitBadInput;
  if (o.threads > 0) omp_set_num_threads(o.threads);

  RunOutcome r;
  try {
    r = runScene(*scene, dir, setup);
  } catch (const std::invalid_argument& e) {
    std::cerr << "error: --restart " << o.restart << ": " << e.what() << "\nlandslide: nothing was written\n";
    return kExitBadInput;
  }
  if (!r.ok) {
    std::cerr << "error: " << r.error << "\nlandslide: the run stopped; everything written before is kept in "
              << dir.string() << " (the last snapshot is the last good state)\n";
    return kExitRunFailed;
  }
  const auto& summary = r.summary;
  if (!o.quiet) {
    // Every run is a phase list (runScene), so every summary lists its phases.
    for (const auto& ph : summary["phases"])
      std::cerr << "landslide: phase " << ph["name"].get<std::string>() << ": " << ph["status"].get<std::string>()
                << ", t = " << ph["start_time_s"].get<double>() << " to " << ph["end_time_s"].get<double>()
                << " s, " << ph["wall_time_s"].get<double>() << " s wall, " << ph["particles"] << " particles\n";
    std::cerr << "landslide: done in " << summary["wall_time_s"].get<double>() << " s";
    // One solver's run: its throughput (a landslide's phases each report their own).
    if (summary.value("pipeline", "") != "landslide" && summary.contains("particle_steps_per_second"))
      std::cerr << " (" << summary["steps"] << " steps, " << summary["particle_steps_per_second"].get<double>()
                << " particle-steps/s)";
    std::cerr << "\n";
    if (summary.contains("runout") && summary["runout"].contains("normalised"))
      std::cerr << "landslide: run-out (L - L0)/L0 = " << summary["runout"]["normalised"].get<double>()
                << " at aspect ratio " << summary["deposit"]["aspect_ratio"].get<double>() << " (Lube et al. 2005: "
                << summary["references"]["lube_2005_normalised_runout"].get<double>() << ")\n";
    if (summary.contains("transition") && summary["transition"].contains("grains"))
      std::cerr << "landslide: transition: " << summary["transition"]["grains"] << " grains, solid fraction "
                << summary["transition"]["solid_fraction"].get<double>() << ", DEM/SPH mass "
                << summary["transition"]["mass_ratio"].get<double>() << "\n";
    if (summary.contains("runout") && summary["runout"].contains("distance_m"))
      std::cerr << "landslide: run-out " << summary["runout"]["distance_m"].get<double>() << " m beyond the toe exit, "
                << "travel angle " << summary["runout"]["travel_angle_deg"].get<double>() << " deg, "
                << summary["deposit"]["fraction_on_slip_plane"].get<double>() << " of the mass on the slip plane\n";
    if (summary.contains("failure")) {
      const auto& f = summary["failure"];
      std::cerr << "landslide: slope " << (f["detected"].get<bool>() ? "FAILED" : "is stable")
                << " (normalised displacement " << f["normalised_displacement"].get<double>() << ", decided by "
                << f["decided_by"].get<std::string>() << ")\n";
    }
  }
  std::cout << "Results: " << fs::absolute(dir).string() << "\n"
            << "  summary:  " << (dir / "summary.json").string() << "\n"
            << "  history:  " << (dir / "history.csv").string() << "\n"
            << "  restart:  landslide run --restart " << (dir / "checkpoint.h5").string() << " --out DIR2\n"
            << "  open in ParaView:  paraview "
            << (dir / (summary.value("solver", "sph") == "dem" ? "dem.pvd" : "sph.pvd")).string() << "\n";
  if (summary.contains("outputs") && summary["outputs"].contains("figure"))
    std::cout << "  deposit:  " << (dir / "analysis" / "deposit.json").string() << "\n"
              << "  picture (the paper's Figure 6):  " << (dir / "landslide.png").string() << "\n"
              << "  the whole run in ParaView:  paraview --script=" << (dir / "landslide.py").string() << "\n";
  else if (summary.contains("outputs"))
    std::cout << "  deposit:  " << (dir / "analysis" / "deposit.json").string() << "\n";
  return kExitOk;
}

}  // namespace landslide::app
