#include <iostream>

#include "Commands.hpp"
#include "RunAnalysis.hpp"
#include "SceneRunner.hpp"

namespace fs = std::filesystem;

namespace landslide::app {

int analyzeCommand(const AnalyzeOptions& o) {
  const fs::path run = o.run;
  if (!fs::exists(run / "sph.pvd")) {
    std::cerr << "error: " << run.string() << " holds no landslide run (no sph.pvd)\nlandslide: nothing was written\n";
    return kExitBadInput;
  }
  const fs::path out = o.out.empty() ? run / "analysis" : fs::path(o.out);
  if (refuseOutputDirectory(out, o.force)) return kExitBadInput;
  try {
    const auto a = analyzeRun(run, out);
    const auto& s = a["slip_surface"];
    std::cout << "landslide analyze: " << (s["found"].get<bool>() ? "slip surface found" : "no slip surface");
    if (s["found"].get<bool>())
      std::cout << " (max depth " << s["max_depth_m"] << " m, length " << s["length_m"] << " m), mobilised volume "
                << a["mobilised_volume_m3"] << " m^3";
    std::cout << "; run-out " << a["runout_distance_m"] << " m\n  results: " << (out / "analysis.json").string()
              << "\n";
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return kExitRunFailed;
  }
  return kExitOk;
}

}  // namespace landslide::app
