#include "pipeline/GrainCalibrationPhase.hpp"

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <sstream>
#include <stdexcept>
#include <type_traits>
#include <variant>

#include "Commands.hpp"
#include "ReposeCalibration.hpp"
#include "pipeline/TransitionPhase.hpp"

namespace fs = std::filesystem;

namespace landslide::app {

namespace {
// FNV-1a: a stable 64-bit digest of the text the calibration depends on (not for security).
std::string digest(const std::string& text) {
  std::uint64_t h = 1469598103934665603ull;
  for (unsigned char ch : text) {
    h ^= ch;
    h *= 1099511628211ull;
  }
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

constexpr const char* kOrigin = "the landslide's grains (transition.calibrate)";
}  // namespace

fs::path calibrationCacheRoot() {
  if (const char* d = std::getenv("LANDSLIDE_CACHE_DIR"); d && *d) return fs::path(d);
  if (const char* x = std::getenv("XDG_CACHE_HOME"); x && *x) return fs::path(x) / "landslide";
  if (const char* home = std::getenv("HOME"); home && *home) return fs::path(home) / ".cache" / "landslide";
  return fs::temp_directory_path() / "landslide-cache";
}

std::string grainReposeScene(const Scene& s) {
  const coupling::GrainShapeDistribution shapes = grainShapes(s);
  const double d = shapes.meanEquivalentDiameter();
  const double L0 = s.number("transition.calibration_heap") * d;
  // The major axes' range as the heap's size range (uniform in [1 - s, 1 + s] d), the aspect ratios at
  // their means: the repose set-up draws one shape with a size spread.
  const double spread = (shapes.major_axis_max - shapes.major_axis_min) / (shapes.major_axis_max + shapes.major_axis_min);
  const bool sphere = shapes.blockiness == 2.0 && shapes.aspect_b_min == 1.0 && shapes.aspect_b_max == 1.0 &&
                      shapes.aspect_c_min == 1.0 && shapes.aspect_c_max == 1.0;
  double v_ref = s.number("contact.reference_speed");
  if (!(v_ref > 0.0)) v_ref = 5.0;  // as the landslide's grains take it (landslideDemSettings)
  std::ostringstream y;
  y.precision(17);
  y << std::boolalpha;
  y << "name: \"grain calibration: repose heap of the landslide's grains\"\n"
    << "solver: dem\n"
    << "dem:\n  setup: repose\n  slice_thickness: " << 3.0 * shapes.major_axis_max
    << "\n  time_step_fraction: " << s.number("dem.time_step_fraction")
    << "\n  max_overlap_ratio: " << s.number("dem.max_overlap_ratio") << "\n"
    << "column:\n  width: " << L0 << "\n  height: " << 2.0 * L0 << "\n  floor_length: 0\n"
    << "particles:\n  shape: " << (sphere ? "sphere" : "superquadric") << "\n  diameter: " << d
    << "\n  size_spread: " << std::min(spread, 0.45) << "\n";
  if (!sphere)
    y << "  aspect_ratio_b: " << 0.5 * (shapes.aspect_b_min + shapes.aspect_b_max)
      << "\n  aspect_ratio_c: " << 0.5 * (shapes.aspect_c_min + shapes.aspect_c_max)
      << "\n  blockiness: " << shapes.blockiness << "\n";
  y << "  density: " << fillSolidDensity(s) << "\n  seed: " << std::get<long>(s.value("transition.seed")) << "\n"
    << "contact:";
  // Every contact key of the landslide's grains, as the schema resolved it, so that a new contact key
  // reaches the heap without being listed here; but the keys of the landslide's own surfaces (the
  // channel's sides, the slip surface), which a heap does not have: there they follow wall_friction.
  for (const auto& [key, value] : s.values()) {
    if (key.rfind("contact.", 0) != 0 || key == "contact.side_wall_friction" || key == "contact.slip_surface_friction")
      continue;
    y << "\n  " << key.substr(8) << ": ";
    if (key == "contact.reference_speed") y << v_ref;
    else std::visit([&y](const auto& x) {
      if constexpr (std::is_same_v<std::decay_t<decltype(x)>, Polyline>) throw std::logic_error("a polyline contact key");
      else y << x;
    }, value);
  }
  y << "\n"
    << "loading:\n  gravity: " << s.number("loading.gravity") << "\n"
    << "time:\n  end: 1.0e6\n"
    << "output:\n  interval: 1.0e6\n";
  return y.str();
}

Scene withCalibratedKeys(const Scene& landslide, const nlohmann::json& keys) {
  std::vector<std::string> sets;
  for (const auto& [k, v] : keys.items()) sets.push_back(sceneOverride(k, v.get<double>()));
  return Scene::parse(landslide.toYaml(), "the landslide scene with its calibrated grains", sets);
}

PhaseRecord GrainCalibrationPhase::run(RunContext& c) {
  const auto wall0 = std::chrono::steady_clock::now();
  const double t = c.sph ? c.sph->end_time : 0.0;
  PhaseRecord r{name(), t, t, 0.0, 0, "completed"};
  const Scene& s = c.scene;
  const std::string text = grainReposeScene(s);
  ReposeCalibrationSpec spec;
  spec.load = [text](const std::vector<std::string>& sets) { return Scene::parse(text, kOrigin, sets); };
  spec.origin = kOrigin;
  spec.target_deg = s.number("material.friction_angle");
  spec.seeds = static_cast<int>(std::get<long>(s.value("transition.calibration_seeds")));
  const Scene base = spec.load({});
  std::ostringstream key;
  key.precision(17);
  key << base.toYaml() << "\ntarget " << spec.target_deg << " search " << spec.search << " " << spec.low << " "
      << spec.high << " trials " << spec.max_trials << " seeds " << spec.seeds << " version " << versionString();
  const fs::path dir = calibrationCacheRoot() / "calibrations" / digest(key.str());
  bool cached = fs::exists(dir / "summary.json");
  nlohmann::json summary;
  try {
    if (cached) {
      std::ifstream in(dir / "summary.json");
      summary = nlohmann::json::parse(in);
    } else {
      if (const std::string why = checkReposeCalibration(spec, base); !why.empty())
        throw std::invalid_argument("material.friction_angle = " + std::to_string(spec.target_deg) +
                                    " deg as the target: " + why);
      if (!c.setup.quiet)
        std::cerr << "landslide: dem.calibrate: the grains' friction for an angle of repose of " << spec.target_deg
                  << " deg, on a repose heap of " << s.number("transition.calibration_heap")
                  << " diameters; cached in " << dir.string() << "\n";
      // The entry counts once its summary.json is written (calibrateRepose writes it when every trial is
      // done): an interrupted calibration leaves a directory without one, which the next run redoes.
      fs::remove_all(dir);
      fs::create_directories(dir);
      std::ofstream(dir / "scene.yaml") << text;
      summary = calibrateRepose(spec, base, dir).summary;
    }
  } catch (const std::exception& e) {
    return failPhase(c, r, std::string("dem.calibrate: ") + e.what(), wall0);
  }
  c.summary["grain_calibration"] = {{"target_repose_deg", spec.target_deg},
                                    {"angle_of_repose_deg", summary.value("angle_of_repose_deg", nlohmann::json())},
                                    {"calibrated", summary.value("calibrated", nlohmann::json::object())},
                                    {"within_tolerance", summary.value("within_tolerance", false)},
                                    {"trials", summary.contains("trials") ? summary["trials"].size() : 0},
                                    {"seeds", spec.seeds},
                                    {"cached", cached},
                                    {"dir", dir.string()}};
  if (!summary.value("within_tolerance", false))
    return failPhase(c, r,
                     "dem.calibrate: no grain friction (or rolling friction) gave the repose heap an angle within 1 deg "
                     "of material.friction_angle = " + std::to_string(spec.target_deg) + " deg; see " +
                         (dir / "trials.csv").string(),
                     wall0);
  r.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  c.calibrated_scene = withCalibratedKeys(s, c.summary["grain_calibration"]["calibrated"]);
  return r;
}

}  // namespace landslide::app
