#include "DemScene.hpp"

#include <cmath>
#include <cstdio>

#include "landslide/coupling/HeapMeasures.hpp"
#include "landslide/dem/ContactCalibration.hpp"

namespace landslide::app {

bool reachesEndWall(double front, const DemSetupSettings& ds) { return front >= ds.floor_length - ds.particles.diameter; }

nlohmann::json columnRunout(const coupling::DepositFront& f, const DemSetupSettings& ds) {
  const double L0 = ds.column_width;
  return {{"initial_length_m", L0},
          {"final_length_m", f.x},
          {"normalised", (f.x - L0) / L0},
          {"reached_end_wall", reachesEndWall(f.x, ds)},
          {"floor_length_m", ds.floor_length},
          {"front_thickness_m", f.thickness}};
}

bool isDemScene(const Scene& scene) { return std::get<std::string>(scene.value("solver")) == "dem"; }

namespace {
dem::ParticleDistribution distributionOf(const Scene& s) {
  dem::ParticleDistribution d;
  d.spheres = std::get<std::string>(s.value("particles.shape")) == "sphere";
  d.diameter = s.number("particles.diameter");
  d.size_spread = s.number("particles.size_spread");
  d.aspect_b = s.number("particles.aspect_ratio_b");
  d.aspect_c = s.number("particles.aspect_ratio_c");
  d.blockiness = s.number("particles.blockiness");
  d.density = s.number("particles.density");
  return d;
}
std::string fmt(double v) {
  char b[64];
  std::snprintf(b, sizeof b, "%g", v);
  return b;
}
}  // namespace

void appendDemProblems(const Scene& s, const std::function<std::string(const std::string&)>& where,
                       std::vector<std::string>& errors) {
  if (!isDemScene(s)) return;
  const dem::ParticleDistribution d = distributionOf(s);
  const double dmax = 2.0 * d.maxBoundingRadius();
  auto need = [&](bool ok, const std::string& key, const std::string& what, const std::string& allowed) {
    if (!ok) errors.push_back(where(key) + ": " + key + " = " + fmt(s.number(key)) + " " + what + "; allowed: " + allowed);
  };
  need(s.number("dem.slice_thickness") >= 2.0 * dmax, "dem.slice_thickness",
       "is thinner than two of the largest particles (" + fmt(dmax) + " m across)", "a number >= " + fmt(2.0 * dmax));
  const std::string setup = std::get<std::string>(s.value("dem.setup"));
  if (setup != "incline") {
    need(s.number("column.width") >= 2.0 * dmax, "column.width", "holds fewer than two particles across",
         "a number >= " + fmt(2.0 * dmax));
    need(s.number("column.height") >= 2.0 * dmax, "column.height", "holds fewer than two particles",
         "a number >= " + fmt(2.0 * dmax));
  }
  if ((setup == "column_collapse" || setup == "repose") && s.number("column.floor_length") > 0.0)
    need(s.number("column.floor_length") > 1.5 * s.number("column.width"), "column.floor_length",
         "leaves no room to run out",
         "0 (sized from the column) or a number > 1.5 column.width (" + fmt(1.5 * s.number("column.width")) + ")");
  if (!(s.number("loading.gravity") > 0.0) && setup != "packing")
    errors.push_back(where("loading.gravity") + ": loading.gravity = 0 leaves a DEM " + setup +
                     " scene without a driving force; allowed: a number in (0, 100]");
  // Resource limit: refuse up front a scene that cannot fit in memory, with the estimate. A whole run
  // peaks at about 2.9 KiB per grain (fields, candidate-pair slots, contact histories, the last good
  // state, the checkpoint and VTU images; /usr/bin/time on column collapses of 2,000 to 41,000 grains):
  // 4 KiB with a margin. The column is filled 15% over before it is trimmed.
  if (setup != "incline") {
    const double volume = s.number("column.width") * s.number("column.height") * s.number("dem.slice_thickness");
    const double count = 1.15 * 0.65 * volume / d.meanVolume();
    const double bytes = count * 4096.0;
    const double available = physicalMemoryBytes();
    if (count > 5.0e7 || (available > 0 && bytes > 0.8 * available))
      errors.push_back(where("particles.diameter") + ": particles.diameter = " + fmt(d.diameter) + " needs about " +
                       fmt(count) + " particles and " + fmt(bytes / 1073741824.0) +
                       " GiB of memory for this column, more than this machine has (" +
                       fmt(available / 1073741824.0) +
                       " GiB); allowed: a diameter that needs less than 80% of the memory and at most 5e7 particles");
  }
}

void applyContactKeys(const Scene& s, dem::DemSettings& st) {
  const auto str = [&](const char* k) { return std::get<std::string>(s.value(k)); };
  st.normal_law = str("contact.normal");
  st.tangential_law = str("contact.tangential");
  st.rolling_law = str("contact.rolling");
  auto& c = st.contact;
  c.youngs_modulus = s.number("contact.youngs_modulus");
  c.poisson_ratio = s.number("contact.poisson_ratio");
  c.restitution = s.number("contact.restitution");
  c.friction = s.number("contact.friction");
  c.rolling_friction = s.number("contact.rolling_friction");
  c.tangential_stiffness_ratio = s.number("contact.tangential_stiffness_ratio");
  st.wall_friction = s.number("contact.wall_friction");
  st.wall_rolling_friction = c.rolling_friction;
}

Vec3 inclineNormal(const DemSetupSettings& ds) {
  const double th = ds.incline_angle_deg * M_PI / 180.0;
  return {std::sin(th), std::cos(th), 0.0};
}

Vec3 inclineDownhill(const DemSetupSettings& ds) {
  const double th = ds.incline_angle_deg * M_PI / 180.0;
  return {std::cos(th), -std::sin(th), 0.0};
}

DemSetupSettings demSetupSettingsFrom(const Scene& s, const std::filesystem::path& scene_file) {
  DemSetupSettings out;
  const auto str = [&](const char* k) { return std::get<std::string>(s.value(k)); };
  out.setup = str("dem.setup");
  out.particles = distributionOf(s);
  out.seed = static_cast<unsigned>(std::get<long>(s.value("particles.seed")));
  out.column_width = s.number("column.width");
  out.column_height = s.number("column.height");
  out.floor_length = s.number("column.floor_length");
  if (!(out.floor_length > 0.0)) {
    // Sized from the column: twice the run-out of the planar law beyond the gate, and ten grains, so that a
    // deposit that runs out as the experiments' does not reach the end wall (a fixed floor made the run-out
    // of a tall column the floor's length).
    const double L0 = out.column_width, a = out.column_height / L0;
    out.floor_length = L0 * (1.0 + 2.0 * coupling::lubeRunout(a)) + 20.0 * out.particles.maxBoundingRadius();
  }
  out.slice_thickness = s.number("dem.slice_thickness");
  out.side_walls = str("dem.slice_sides") == "walls";
  out.side_wall_friction = s.number("contact.side_wall_friction");
  out.front_thickness = s.number("runout.front_thickness");
  out.incline_angle_deg = s.number("incline.angle");
  out.incline_length = s.number("incline.length");
  out.settle_time = s.number("dem.settle_time");
  out.end_time = s.number("time.end");
  out.output_interval = s.number("output.interval");
  out.history_interval = s.number("output.history_interval");
  out.gravity = s.number("loading.gravity");
  out.gate_speed = s.number("repose.gate_speed");
  if (!(out.gate_speed > 0.0)) out.gate_speed = 0.2 * std::sqrt(std::max(out.gravity, 1e-3) * out.particles.diameter);
  out.write_shapes = std::get<bool>(s.value("output.dem_shapes"));
  const std::string mesh = str("walls.mesh");
  if (!mesh.empty()) {
    std::filesystem::path m(mesh);
    out.mesh = m.is_absolute() ? m : scene_file.parent_path() / m;
  }

  auto& st = out.settings;
  applyContactKeys(s, st);
  auto& c = st.contact;
  st.gravity = Vec3(0.0, -out.gravity, 0.0);
  const double g = std::max(out.gravity, 1e-3);
  const double height = out.setup == "incline" ? out.incline_length * std::sin(out.incline_angle_deg * M_PI / 180)
                                               : out.column_height;
  double v_ref = s.number("contact.reference_speed");
  if (!(v_ref > 0.0)) v_ref = std::max(0.1, std::sqrt(2.0 * g * height));
  st.reference_speed = v_ref;
  const double d = out.particles.diameter;
  const double m = out.particles.density * out.particles.meanVolume();
  c.normal_stiffness = s.number("contact.normal_stiffness");
  if (!(c.normal_stiffness > 0.0))  // a mean particle hitting a wall at v_ref: peak overlap target * d
    c.normal_stiffness = dem::linearStiffnessFromOverlap(m, v_ref, s.number("contact.target_overlap") * d);
  st.time_step_fraction = s.number("dem.time_step_fraction");
  st.max_overlap_ratio = s.number("dem.max_overlap_ratio");
  st.rest_kinetic_energy = s.number("dem.rest_kinetic_energy_ratio") * m * g * d;
  st.rest_time = s.number("dem.rest_time");
  out.runout_rest_peak_fraction = s.number("dem.rest_kinetic_energy_fraction");
  if (out.setup == "incline") {
    st.periodic_z = false;
  } else {
    st.periodic_z = !out.side_walls;
    st.width = out.slice_thickness;
    const double L = out.setup == "packing" ? out.column_width : out.floor_length;
    st.box_lower = Vec3(-0.5 * L, -0.5 * out.column_height, -1e30);
    st.box_upper = Vec3(1.5 * L, 20.0 * out.column_height + 1.0, 1e30);
  }
  return out;
}

}  // namespace landslide::app
