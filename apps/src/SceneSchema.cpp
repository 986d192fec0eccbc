#include "SceneSchema.hpp"

#include <algorithm>
#include <sstream>

namespace landslide::app {

namespace {
KeySpec number(std::string path, std::string def, std::optional<double> min, std::optional<double> max,
               std::string unit, std::string doc, bool min_incl = true, bool max_incl = true) {
  KeySpec k{std::move(path), ValueType::Number, std::move(def), min, max, min_incl, max_incl, {}, std::move(unit),
            std::move(doc)};
  return k;
}
KeySpec positive(std::string path, std::string def, std::string unit, std::string doc) {
  return number(std::move(path), std::move(def), 0.0, std::nullopt, std::move(unit), std::move(doc), false);
}
KeySpec choice(std::string path, std::string def, std::vector<std::string> choices, std::string doc) {
  KeySpec k{std::move(path), ValueType::String, std::move(def), {}, {}, true, true, std::move(choices), "",
            std::move(doc)};
  return k;
}
KeySpec boolean(std::string path, std::string def, std::string doc) {
  return {std::move(path), ValueType::Boolean, std::move(def), {}, {}, true, true, {}, "", std::move(doc)};
}

std::vector<KeySpec> buildKeys() {
  std::vector<KeySpec> k;
  k.push_back({"name", ValueType::String, "\"\"", {}, {}, true, true, {}, "", "free text naming the scene"});
  k.push_back(choice("solver", "sph", {"sph", "dem"},
                     "sph: the elasto-plastic slope (sections geometry, material, sph, loading, failure); "
                     "dem: a granular scene (sections dem, column, incline, particles, contact, walls)"));
  KeySpec dim{"dimension", ValueType::Integer, "2", {}, {}, true, true, {"2", "3"}, "",
              "2: plane strain; 3: a slice of thickness geometry.width, periodic in z"};
  k.push_back(dim);
  k.push_back({"geometry.surface", ValueType::Polyline, "[[0, 10], [15, 10], [35, 0], [50, 0]]", {}, {}, true, true,
               {}, "m", "ground-surface polyline [[x, y], ...] left to right (x never decreasing; a vertical face is two "
               "points with the same x), every y at or above geometry.base"});
  k.push_back(number("geometry.base", "0", std::nullopt, std::nullopt, "m", "elevation of the fixed base"));
  k.push_back(choice("geometry.base_wall", "no_slip", {"no_slip", "roller", "friction"},
                     "the base: no_slip (fixed), roller (free slip along it) or friction (Coulomb friction of "
                     "geometry.wall_friction_angle along it)"));
  k.push_back(choice("geometry.end_walls", "roller", {"roller", "no_slip", "friction"},
                     "both end walls: roller (free slip, no normal motion), no_slip (fixed) or friction (Coulomb)"));
  k.push_back(number("geometry.wall_friction_angle", "~", 0.0, 90.0, "deg",
                     "friction angle of the friction walls (mu = tan of it); default: material.friction_angle",
                     true, false));
  k.push_back(number("geometry.wall_height", "0", 0.0, std::nullopt, "m",
                     "height of both end walls above the base (a tank); 0: the surface at that end plus two spacings"));
  k.push_back(positive("geometry.width", "3.0", "m",
                       "thickness of the periodic slice (dimension 3); at least twice the neighbour search radius"));

  k.push_back(choice("material.model", "drucker_prager", {"drucker_prager", "linear_elastic"},
                     "constitutive model"));
  k.push_back(positive("material.density", "2038", "kg/m^3", "density"));
  k.push_back(positive("material.youngs_modulus", "200.0e6", "Pa", "Young's modulus E"));
  k.push_back(number("material.poisson_ratio", "0.25", -1.0, 0.5, "", "Poisson's ratio", false, false));
  k.push_back(number("material.cohesion", "3000", 0.0, std::nullopt, "Pa", "physical cohesion c (stage 2)"));
  k.push_back(number("material.friction_angle", "20", 0.0, 90.0, "deg", "friction angle phi", true, false));
  k.push_back(number("material.dilatancy_angle", "~", 0.0, 90.0, "deg",
                     "dilatancy angle psi; beta from it by eq. 8; default: equal to friction_angle (beta = alpha)",
                     true, false));
  k.push_back(number("material.hardening", "0", 0.0, std::nullopt, "Pa", "linear hardening h of k (eq. 15)"));

  k.push_back(number("material.porosity", "0.4", 0.0, 1.0, "",
                     "porosity n of the soil: the DEM grains of the landslide pack to the solid fraction 1 - n",
                     false, false));
  k.push_back(number("material.void_ratio", "0", 0.0, 10.0, "",
                     "void ratio e; when > 0 it sets the solid fraction 1 / (1 + e) instead of material.porosity"));

  k.push_back(positive("sph.spacing", "0.5", "m", "initial particle spacing dx"));
  k.push_back(number("sph.smoothing_ratio", "1.3", 1.0, 2.0, "", "smoothing length h / dx"));
  k.push_back(choice("sph.kernel", "wendland_c2", {"wendland_c2", "cubic_spline"}, "smoothing kernel"));
  k.push_back(number("sph.artificial_viscosity_alpha", "0.1", 0.0, 10.0, "", "Monaghan viscosity, linear term"));
  k.push_back(number("sph.artificial_viscosity_beta", "0.0", 0.0, 10.0, "", "Monaghan viscosity, quadratic term"));
  k.push_back(number("sph.artificial_stress", "0.3", 0.0, 1.0, "",
                     "tensile-instability correction coefficient epsilon; 0 disables it"));
  k.push_back(number("sph.artificial_stress_exponent", "2.55", 1.0, 10.0, "", "exponent n of f^n"));
  k.push_back(boolean("sph.gradient_correction", "true",
                      "Randles-Libersky correction of the velocity gradient near free surfaces"));
  KeySpec layers{"sph.boundary_layers", ValueType::Integer, "3", 1.0, 10.0, true, true, {}, "",
                 "layers of boundary particles; must cover the kernel support"};
  k.push_back(layers);
  k.push_back(number("sph.neighbour_skin", "0.25", 0.0, 2.0, "", "Verlet skin of the neighbour list, fraction of h"));

  k.push_back(choice("loading.mode", "two_stage", {"two_stage", "gravity", "dynamic"},
                     "two_stage: damped gravity then physical cohesion; gravity: stage 1 only; "
                     "dynamic: undamped from rest"));
  k.push_back(number("loading.gravity", "9.81", 0.0, 100.0, "m/s^2", "gravity, acting along -y"));
  k.push_back(positive("loading.gravity_cohesion", "1.0e6", "Pa", "large cohesion of stage 1"));
  k.push_back(number("loading.damping_ratio", "0.02", 0.0, 10.0, "", "zeta of the stage-1 damping (eq. 18)"));
  k.push_back(positive("loading.equilibrium_speed", "1.0e-4", "m/s",
                       "stage 1 ends once the mean speed stays below this"));
  k.push_back(number("loading.equilibrium_window", "0.1", 0.0, std::nullopt, "s", "... for this long"));
  k.push_back(number("loading.gravity_min_time", "0.2", 0.0, std::nullopt, "s", "shortest stage 1"));
  k.push_back(positive("loading.gravity_max_time", "3.0", "s", "longest stage 1"));

  k.push_back(choice("loading.initial_stress", "none", {"none", "geostatic"},
                     "loading.mode dynamic: the soil starts stress-free (none) or in the at-rest state "
                     "sigma_yy = -rho g (surface - y), sigma_xx = sigma_zz = k0 sigma_yy (geostatic)"));
  k.push_back(number("loading.k0", "0", 0.0, 2.0, "", "at-rest earth pressure coefficient; 0: Jaky's 1 - sin(phi)"));
  k.push_back(positive("time.end", "10.0", "s", "end time (safety limit of the failure stage)"));
  k.push_back(number("time.rest_speed", "0", 0.0, std::nullopt, "m/s",
                     "loading.mode dynamic: the run ends once the mass-weighted mean speed, having exceeded this, "
                     "stays below it for time.rest_window; 0: run to time.end"));
  k.push_back(positive("time.rest_window", "0.1", "s", "... for this long"));
  k.push_back(number("time.cfl", "0.2", 0.0, 1.0, "", "CFL factor: dt = cfl h / (c_p + v_max)", false, true));
  k.push_back(positive("output.interval", "0.25", "s", "simulated time between VTU snapshots"));
  k.push_back(choice("output.vtu_encoding", "inline_base64", {"inline_base64", "appended_raw"},
                     "array storage in the VTU files; appended_raw is unreadable by Debian 12's ParaView 5.11"));
  k.push_back(boolean("output.analyze_failure", "true",
                      "after a failed two-stage run, run the filters (slip surface, mobilised mass, ...) into "
                      "DIR/analysis"));
  k.push_back(positive("output.history_interval", "0.01", "s", "simulated time between history.csv rows"));
  k.push_back(boolean("output.dem_shapes", "false",
                      "also write every snapshot's particles as tessellated super-quadric surfaces "
                      "(dem_shapes/*.vtu) so ParaView shows their true shape"));

  k.push_back(positive("failure.displacement_threshold", "0.001", "",
                       "failed if mean displacement / slope height exceeds this at the critical point"));
  k.push_back(positive("failure.acceleration_tolerance", "0.005", "m/s^2",
                       "critical point: |dV/dt| of the mean speed below this"));
  k.push_back(number("failure.min_time", "0.5", 0.0, std::nullopt, "s",
                     "time after the cohesion drop before a decision may be taken"));
  k.push_back(positive("failure.window", "0.5", "s", "time window over which dV/dt is fitted (least squares)"));
  k.push_back(number("failure.projection_time", "1.0", 0.0, std::nullopt, "s",
                     "stable only if the displacement extrapolated this far at its current rate stays below the "
                     "threshold"));
  k.push_back(number("failure.slope_height", "0", 0.0, std::nullopt, "m",
                     "height normalising the displacement; 0: highest minus lowest surface point"));
  k.push_back(boolean("failure.stop_on_decision", "true", "stop the run once failed/stable is decided"));

  // The landslide: SPH failure -> transition -> DEM run-out -> deposit (solver: sph, runout.method: dem).
  k.push_back(choice("runout.method", "none", {"none", "dem", "sph"},
                     "none: the run ends at the failure decision; dem: a failed slope is handed over to "
                     "super-quadric DEM grains (transition.*) that run out to rest on the failed slip plane; "
                     "sph: the SPH run continues with the residual cohesion until the mass is at rest"));
  k.push_back(positive("runout.max_time", "30", "s", "longest run-out after the failure decision (it ends at rest)"));
  k.push_back(number("runout.residual_cohesion", "0", 0.0, std::nullopt, "Pa",
                     "runout.method sph: the post-failure cohesion of the run-out"));
  k.push_back(positive("runout.rest_speed", "0.01", "m/s",
                       "runout.method sph: at rest once the mass-weighted mean speed of the soil stays below this for "
                       "time.rest_window"));
  k.push_back(positive("runout.output_interval", "0.25", "s", "simulated time between DEM snapshots (dem.pvd)"));
  k.push_back(number("runout.front_thickness", "0", 0.0, std::nullopt, "m",
                     "the thinnest deposit counted in the run-out's front: a bin of two body sizes is deposit while "
                     "its solid thickness is at least this or a quarter of the body size (grain diameter, SPH "
                     "spacing), whichever is larger; 0: the quarter size"));
  k.push_back(positive("transition.major_axis_min", "0.25", "m", "grain major axis 2a uniform from this ..."));
  k.push_back(positive("transition.major_axis_max", "0.50", "m", "... to this (paper: 0.25-0.50 m)"));
  k.push_back(number("transition.aspect_ratio_b_min", "0.8", 0.2, 1.0, "", "b/a uniform from this ..."));
  k.push_back(number("transition.aspect_ratio_b_max", "0.9", 0.2, 1.0, "", "... to this (paper: 0.8-0.9)"));
  k.push_back(number("transition.aspect_ratio_c_min", "0.7", 0.2, 1.0, "", "c/a uniform from this ..."));
  k.push_back(number("transition.aspect_ratio_c_max", "0.8", 0.2, 1.0, "", "... to this (paper: 0.7-0.8)"));
  k.push_back(number("transition.blockiness", "2.0", 2.0, 20.0, "",
                     "super-quadric exponent n of the grains: 2 an ellipsoid (the paper's fairly rounded grains)"));
  k.push_back(number("transition.slice_thickness", "0", 0.0, std::nullopt, "m",
                     "thickness of the periodic DEM slice of a plane-strain landslide; 0: three of the largest "
                     "grains; a 3D slice uses geometry.width"));
  k.push_back(number("transition.floor_length", "0", 0.0, std::nullopt, "m",
                     "length of flat floor beyond the end of the SPH ground for the run-out; 0: three slope heights"));
  KeySpec tseed{"transition.seed", ValueType::Integer, "1", 0.0, 2147483647.0, true, true, {}, "",
                "random seed of the grains' sizes, shapes, orientations and lattice jitter"};
  k.push_back(tseed);
  KeySpec stages{"transition.growth_stages", ValueType::Integer, "30", 1.0, 1000.0, true, true, {}, "",
                 "stages of the radius growth that packs the grains into the mobilised region"};
  k.push_back(stages);
  k.push_back(boolean("transition.calibrate", "false",
                      "calibrate the grains before the fill: the contact.friction (then contact.rolling_friction) "
                      "that gives a repose heap of these grains an angle of repose within 1 deg of "
                      "material.friction_angle, cached by the parameters"));
  KeySpec cseeds{"transition.calibration_seeds", ValueType::Integer, "1", 1.0, 64.0, true, true, {}, "",
                 "heaps per calibration trial (their mean angle)"};
  k.push_back(cseeds);
  k.push_back(number("transition.calibration_heap", "20", 6.0, 200.0, "",
                     "the calibration heap's column width in mean grain diameters (its height twice that)"));

  // DEM scenes (solver: dem).
  k.push_back(choice("dem.setup", "column_collapse", {"column_collapse", "packing", "incline", "repose"},
                     "column_collapse: settle a column behind a gate, lift it, run out to rest; packing: pour into a "
                     "box of width column.width and settle; incline: one particle released on a plane; repose: the "
                     "column's gate lifted slowly (repose.gate_speed), the heap's angle of repose measured"));
  k.push_back(number("repose.gate_speed", "0", 0.0, std::nullopt, "m/s",
                     "speed at which the repose set-up lifts its gate; 0: 0.2 sqrt(g d) (slow: the column drains "
                     "quasi-statically into a heap)"));
  k.push_back(positive("dem.slice_thickness", "0.04", "m",
                       "thickness of the quasi-2D slice, periodic in z; at least twice the largest particle"));
  k.push_back(choice("dem.slice_sides", "periodic", {"periodic", "walls"},
                     "column_collapse and repose: the slice's two sides periodic, or walls (a channel, as in the "
                     "experiments) with contact.side_wall_friction"));
  k.push_back(number("dem.time_step_fraction", "0.1", 0.0, 0.3, "",
                     "time step as a fraction of the shortest collision time", false, true));
  k.push_back(number("dem.max_overlap_ratio", "0.25", 0.0, 1.0, "",
                     "guard: stop when an overlap exceeds this fraction of the smaller equivalent radius", false, true));
  k.push_back(positive("dem.rest_kinetic_energy_ratio", "1.0e-4", "",
                       "at rest when the mean kinetic energy per particle is below this times m g d (mean mass, "
                       "gravity, mean diameter) ..."));
  k.push_back(positive("dem.rest_time", "0.05", "s", "... for this long"));
  k.push_back(number("dem.rest_kinetic_energy_fraction", "0", 0.0, 1.0, "",
                     "or, in a run-out (the landslide's, a column collapse's or a repose heap's after the release), "
                     "when the total kinetic energy stays below this fraction of its peak for dem.rest_time "
                     "(0: off)", true, false));
  k.push_back(positive("dem.settle_time", "2.0", "s",
                       "longest settling of the column or packing before the gate is lifted (or the run ends)"));
  k.push_back(positive("column.width", "0.1", "m", "initial length L0 of the column (and the packing box width)"));
  k.push_back(positive("column.height", "0.1", "m", "initial height H0 of the column after trimming its top"));
  k.push_back(number("column.floor_length", "0", 0.0, std::nullopt, "m",
                     "length of the floor from the back wall; an end wall stands there. 0: sized from the column, "
                     "L0 (1 + 2 r) + ten grain diameters, r the normalised run-out of Lube et al. (2005) for a = H0/L0"));
  k.push_back(number("incline.angle", "20", 0.0, 89.0, "deg", "inclination of the plane (dem.setup: incline)", false, true));
  k.push_back(positive("incline.length", "0.5", "m", "the incline run ends once the particle travelled this far"));
  k.push_back(choice("particles.shape", "sphere", {"sphere", "superquadric"}, "particle shape"));
  k.push_back(positive("particles.diameter", "0.01", "m", "mean volume-equivalent diameter d"));
  k.push_back(number("particles.size_spread", "0.1", 0.0, 0.5, "",
                     "diameters uniform in [1 - s, 1 + s] d", true, false));
  k.push_back(number("particles.aspect_ratio_b", "1.0", 0.2, 5.0, "", "super-quadric semi-axis ratio b/a"));
  k.push_back(number("particles.aspect_ratio_c", "1.0", 0.2, 5.0, "", "super-quadric semi-axis ratio c/a"));
  k.push_back(number("particles.blockiness", "2.0", 2.0, 20.0, "",
                     "super-quadric exponent n: 2 an ellipsoid, larger more box-like"));
  k.push_back(positive("particles.density", "2500", "kg/m^3", "particle (solid) density"));
  KeySpec seed{"particles.seed", ValueType::Integer, "1", 0.0, 2147483647.0, true, true, {}, "",
               "random seed of sizes, orientations and the lattice jitter"};
  k.push_back(seed);
  k.push_back(choice("contact.normal", "linear", {"linear", "hertz"}, "normal contact law"));
  k.push_back(choice("contact.tangential", "linear", {"linear", "mindlin"}, "tangential contact law"));
  k.push_back(choice("contact.rolling", "none", {"none", "elastic_plastic"}, "rolling-resistance law"));
  k.push_back(number("contact.friction", "0.5", 0.0, 10.0, "", "particle-particle sliding friction mu"));
  k.push_back(number("contact.wall_friction", "0.5", 0.0, 10.0, "", "particle-wall sliding friction"));
  k.push_back(number("contact.side_wall_friction", "~", 0.0, 10.0, "",
                     "dem.slice_sides walls: the channel sides' sliding friction; default: contact.wall_friction"));
  k.push_back(number("contact.slip_surface_friction", "~", 0.0, 10.0, "",
                     "the landslide run-out: sliding friction of the grains on the failed slip surface (the ground "
                     "beyond it has contact.wall_friction); default: contact.wall_friction"));
  k.push_back(number("contact.rolling_friction", "0.0", 0.0, 1.0, "",
                     "rolling-resistance coefficient mu_r (particles and walls)"));
  k.push_back(number("contact.restitution", "0.5", 0.0, 1.0, "", "normal coefficient of restitution e", false, true));
  k.push_back(positive("contact.youngs_modulus", "1.0e7", "Pa", "particle Young's modulus (hertz, mindlin)"));
  k.push_back(number("contact.poisson_ratio", "0.25", 0.0, 0.5, "", "particle Poisson's ratio", true, false));
  k.push_back(number("contact.normal_stiffness", "0", 0.0, std::nullopt, "N/m",
                     "linear law stiffness k_n; 0: from contact.target_overlap"));
  k.push_back(number("contact.target_overlap", "0.02", 0.0, 0.1, "",
                     "linear law: peak overlap / d of a mean particle hitting at contact.reference_speed", false, true));
  k.push_back(number("contact.reference_speed", "0", 0.0, std::nullopt, "m/s",
                     "impact speed for the stiffness and the Hertz time step; 0: sqrt(2 g column.height)"));
  k.push_back(number("contact.tangential_stiffness_ratio", "0.2857142857", 0.0, 10.0, "",
                     "linear tangential law: k_t / k_n (2/7: equal normal and tangential periods)", false, true));
  k.push_back({"walls.mesh", ValueType::String, "\"\"", {}, {}, true, true, {}, "",
               "an extra wall from an STL file (ASCII or binary) or VTK polydata (.vtp), relative to the scene file; empty: none"});
  return k;
}

std::size_t editDistance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> prev(b.size() + 1), cur(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) prev[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    cur[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j)
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1)});
    std::swap(prev, cur);
  }
  return prev[b.size()];
}

std::string formatNumber(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}
}  // namespace

const std::vector<KeySpec>& sceneKeys() {
  static const std::vector<KeySpec> keys = buildKeys();
  return keys;
}

const KeySpec* findKey(const std::string& path) {
  for (const auto& k : sceneKeys())
    if (k.path == path) return &k;
  return nullptr;
}

std::string closestKey(const std::string& path) {
  std::string best;
  std::size_t best_d = std::string::npos;
  const auto leaf = [](const std::string& p) { return p.substr(p.rfind('.') + 1); };
  for (const auto& k : sceneKeys()) {
    // A key in the wrong section ("sph.cohesion") is found through its last part.
    const std::size_t d = std::min(editDistance(path, k.path), editDistance(leaf(path), leaf(k.path)) + 1);
    if (d < best_d) {
      best_d = d;
      best = k.path;
    }
  }
  return best_d <= std::max<std::size_t>(3, path.size() / 3) ? best : std::string();
}

std::string describeAllowed(const KeySpec& k) {
  if (!k.choices.empty()) {
    std::string s = "one of: ";
    for (std::size_t i = 0; i < k.choices.size(); ++i) s += (i ? ", " : "") + k.choices[i];
    return s;
  }
  switch (k.type) {
    case ValueType::Boolean: return "true or false";
    case ValueType::String: return "a string";
    case ValueType::Polyline: return "a list of at least two [x, y] points, left to right (x never decreasing, a vertical face as two points with one x)";
    default: break;
  }
  std::string what = k.type == ValueType::Integer ? "an integer" : "a finite number";
  if (k.min && k.max)
    return what + " in " + (k.min_inclusive ? "[" : "(") + formatNumber(*k.min) + ", " + formatNumber(*k.max) +
           (k.max_inclusive ? "]" : ")");
  if (k.min) return what + (k.min_inclusive ? " >= " : " > ") + formatNumber(*k.min);
  if (k.max) return what + (k.max_inclusive ? " <= " : " < ") + formatNumber(*k.max);
  return what;
}

}  // namespace landslide::app
