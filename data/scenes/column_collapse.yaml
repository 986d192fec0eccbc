# Granular column collapse in SPH: the aluminium-rod experiment of Bui, Fukagawa, Sako & Ohno (2008).
# A column 0.2 m long and 0.1 m high (aspect ratio a = H0/L0 = 0.5) against the left wall of a 0.5 m
# tank, released at t = 0 (the gate removed at once): gravity and the physical strength from the start,
# no damping stage (loading.mode: dynamic), run until the mass is at rest. The column starts in the
# at-rest state the gate held it in (loading.initial_stress: geostatic, k0 = 1 - sin(phi) of Jaky);
# starting stress-free instead changes the run-out by about 1% (it first falls under its own weight).
#
# Parameters, as Bui et al. (2008) used them for the rods (and most SPH studies of this case since):
# - friction angle 19.8 deg (measured for the rods), cohesion 0, dilatancy 0 (non-associated, beta = 0);
# - bulk unit weight 20.4 kN/m^3, i.e. density 2080 kg/m^3;
# - E = 0.84 MPa, nu = 0.3: a soft elastic modulus, as Bui et al. chose it; the deposit does not depend
#   on E once the elastic strains are small (rho g H0 / E = 0.24% here), and a low E gives a slow P
#   wave and so a long time step.
# - a friction base of the rods' own friction angle (geometry.base_wall: friction, wall_friction_angle
#   defaulting to material.friction_angle: the rough floor fails in the rods next to it), free-slip
#   (roller) tank walls (glass). Not no_slip: a no-slip wall resists only through the soil's shear stress
#   next to it and the artificial viscosity, and the spreading front is a stress-free sheet (extension
#   puts it at the yield cone's apex), so on a no-slip floor the front slid further the finer the
#   spacing (normalised run-out 1.29, 1.38, 1.55 at dx = 10, 5, 2.5 mm, the finest into the end wall);
#   the friction wall holds the sheet's weight whatever its stress and brakes it by mu g.
# - dilatancy 0: the failure plane forms at Roscoe's 45 + psi/2 = 45 deg, not Rankine's 45 + phi/2 =
#   54.9 deg (which an associated material, dilatancy_angle = friction_angle, gives; see
#   tests/validation/ColumnCollapseTest.cpp).
# Other aspect ratios: --set geometry.surface='[[0, H0], [L0, H0], [L0, 0], [0.5, 0]]'.
name: "Column collapse, Bui et al. (2008), a = 0.5"
dimension: 2
geometry:
  surface: [[0, 0.1], [0.2, 0.1], [0.2, 0], [0.5, 0]]
  base: 0
  base_wall: friction
  end_walls: roller
  wall_height: 0.15
material:
  model: drucker_prager
  density: 2080
  youngs_modulus: 0.84e6
  poisson_ratio: 0.3
  cohesion: 0
  friction_angle: 19.8
  dilatancy_angle: 0
sph:
  spacing: 0.005
  smoothing_ratio: 1.3
  kernel: wendland_c2
loading:
  mode: dynamic
  gravity: 9.81
  initial_stress: geostatic
time:
  end: 1.5
  cfl: 0.2
  rest_speed: 1.0e-3
  rest_window: 0.1
output:
  interval: 0.05
  history_interval: 0.005
