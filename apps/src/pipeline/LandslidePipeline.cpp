#include "pipeline/LandslidePipeline.hpp"

#include <iostream>

#include "AtomicFile.hpp"
#include "LandslideOutputs.hpp"
#include "pipeline/DemRunoutPhase.hpp"
#include "pipeline/DepositPhase.hpp"
#include "pipeline/SphFailurePhase.hpp"
#include "pipeline/TransitionPhase.hpp"

namespace fs = std::filesystem;

namespace landslide::app {

bool isLandslideScene(const Scene& scene) {
  return std::get<std::string>(scene.value("solver")) == "sph" &&
         std::get<std::string>(scene.value("runout.method")) == "dem";
}

std::vector<std::unique_ptr<Phase>> landslidePhases() {
  std::vector<std::unique_ptr<Phase>> p;
  p.push_back(std::make_unique<SphFailurePhase>());
  p.push_back(std::make_unique<TransitionPhase>());
  p.push_back(std::make_unique<DemRunoutPhase>());
  p.push_back(std::make_unique<DepositPhase>());
  return p;
}

namespace {
// With --force only what a landslide run writes beyond the SPH run's own files is removed.
void clearPreviousLandslide(const fs::path& dir) {
  std::error_code ec;
  for (const char* f : {"dem.pvd", "dem_history.csv", "walls.vtp", "landslide.png", "landslide.py", "plot_landslide.py"})
    fs::remove(dir / f, ec);
  fs::remove_all(dir / "dem", ec);
}
nlohmann::json toJson(const PhaseRecord& r) {
  return {{"name", r.name},       {"start_time_s", r.start_time_s}, {"end_time_s", r.end_time_s},
          {"wall_time_s", r.wall_time_s}, {"particles", r.particles},     {"status", r.status}};
}
}  // namespace

RunOutcome runLandslide(const Scene& scene, const fs::path& dir, const RunSetup& setup) {
  if (fs::exists(dir)) clearPreviousLandslide(dir);
  RunContext c{dir, scene, setup, {}, {}, false, true, "", std::nullopt, std::nullopt, std::nullopt};
  for (const auto& phase : landslidePhases()) {
    if (c.finished || !c.ok) break;
    if (!setup.quiet) std::cerr << "landslide: phase " << phase->name() << "\n";
    c.phases.push_back(phase->run(c));
  }
  double wall = 0.0;
  for (const auto& r : c.phases) wall += r.wall_time_s;
  nlohmann::json phases = nlohmann::json::array();
  for (const auto& r : c.phases) phases.push_back(toJson(r));
  c.summary["phases"] = phases;
  c.summary["pipeline"] = "landslide";
  c.summary["wall_time_s"] = wall;
  if (c.transition && c.runout && c.ok) {
    writeParaviewScript(c);
    writeLandslideFigure(c);
    c.summary["outputs"] = {{"sph", "sph.pvd"}, {"dem", "dem.pvd"}, {"walls", "walls.vtp"},
                            {"figure", "landslide.png"}, {"paraview_script", "landslide.py"},
                            {"deposit", "analysis/deposit.json"}};
  }
  if (!c.ok) c.summary["error"] = c.error;
  writeFileAtomically(dir / "summary.json", c.summary.dump(2) + "\n");
  RunOutcome out;
  out.ok = c.ok;
  out.error = c.error;
  out.summary = c.summary;
  return out;
}

}  // namespace landslide::app
