#pragma once
// The DEM keys of a scene (solver: dem): which scenes are DEM ones, their key checks, and the settings
// of a DEM set-up resolved from them (DemSetupSettings: solver settings, particle distribution, and
// the set-up: column collapse, packing, incline, repose).
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "Scene.hpp"
#include "landslide/coupling/DepositMeasures.hpp"
#include "landslide/dem/DemSolver.hpp"
#include "landslide/dem/ParticleDistribution.hpp"

namespace landslide::app {

struct DemSetupSettings {
  std::string setup;  // column_collapse, packing, incline, repose
  dem::DemSettings settings;
  dem::ParticleDistribution particles;
  unsigned seed = 1;
  double column_width = 0.1, column_height = 0.1, floor_length = 0.6, slice_thickness = 0.04;
  double incline_angle_deg = 20.0, incline_length = 0.5;
  double settle_time = 2.0, end_time = 10.0, output_interval = 0.25, history_interval = 0.01;
  double gravity = 9.81;
  double gate_speed = 0.0;  // repose: m/s, resolved (never 0)
  // The run-out's (not the settling's) rest rule against the peak kinetic energy since the release.
  double runout_rest_peak_fraction = 0.0;
  // The slice's sides as walls (a channel) instead of periodic, with their own sliding friction.
  bool side_walls = false;
  double side_wall_friction = 0.5;
  // column_collapse: the thinnest deposit counted in the run-out's front (runout.front_thickness; 0: d/4).
  double front_thickness = 0.0;
  std::filesystem::path mesh;  // empty: none
  bool write_shapes = false;
};

// The incline set-up's plane: its outward normal (sin, cos, 0) and the direction down it (cos, -sin, 0).
Vec3 inclineNormal(const DemSetupSettings& ds);
Vec3 inclineDownhill(const DemSetupSettings& ds);

bool isDemScene(const Scene& scene);
// A deposit front (or heap) within a mean diameter of the end wall was stopped by it: its run-out is
// only a lower bound.
bool reachesEndWall(double front, const DemSetupSettings& ds);
// A column collapse's `runout` as summary.json and `landslide analyze` report it, from its deposit front:
// initial_length_m (L0, the column on x in [0, L0]), final_length_m, normalised (L - L0)/L0,
// reached_end_wall, floor_length_m, front_thickness_m.
nlohmann::json columnRunout(const coupling::DepositFront& f, const DemSetupSettings& ds);
// The contact.* keys (laws, modulus, restitution, friction, rolling) into DEM settings: a DEM scene's
// and the landslide's grains read them alike.
void applyContactKeys(const Scene& scene, dem::DemSettings& settings);
// `scene_file` locates walls.mesh when it is relative.
DemSetupSettings demSetupSettingsFrom(const Scene& scene, const std::filesystem::path& scene_file);
// Problems across DEM keys (Scene::parse reports them with the others); `where` names a key's line.
void appendDemProblems(const Scene& scene, const std::function<std::string(const std::string&)>& where,
                       std::vector<std::string>& errors);

}  // namespace landslide::app
