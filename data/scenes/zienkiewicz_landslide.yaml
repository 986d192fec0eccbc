# The whole landslide of Lemiale, Mead & Cleary (Figures 5-6): the 10 m, 2:1 slope of Zienkiewicz et al.
# (1975) at c = 3 kPa, plane strain, 0.5 m spacing. SPH takes it from rest to failure; the mass above the
# slip surface is handed over to super-quadric DEM grains (major axis 0.25-0.50 m, aspect ratios
# 0.8-0.9 and 0.7-0.8, as in the paper; non-cohesive) that run out on the failed slip plane to rest.
name: "Zienkiewicz et al. (1975) slope, c = 3 kPa: SPH failure -> DEM run-out"
dimension: 2
geometry:
  surface: [[0, 10], [15, 10], [35, 0], [50, 0]]
  base: 0
material:
  model: drucker_prager
  density: 2038
  youngs_modulus: 200.0e6
  poisson_ratio: 0.25
  cohesion: 3000
  friction_angle: 20
  hardening: 0
  porosity: 0.4          # solid fraction 0.6 of the grain fill
sph:
  spacing: 0.5
  smoothing_ratio: 1.3
  kernel: wendland_c2
loading:
  mode: two_stage
  gravity: 9.81
  gravity_cohesion: 1.0e6
  damping_ratio: 0.02
time:
  end: 6.0
  cfl: 0.2
output:
  interval: 0.25
failure:
  displacement_threshold: 0.001
runout:
  method: dem
  max_time: 20
  output_interval: 0.25
transition:
  major_axis_min: 0.25
  major_axis_max: 0.50
  aspect_ratio_b_min: 0.8
  aspect_ratio_b_max: 0.9
  aspect_ratio_c_min: 0.7
  aspect_ratio_c_max: 0.8
  blockiness: 2.0        # ellipsoids: the paper's "fairly rounded" grains
# Grain contacts: linear spring-dashpot, stiffness from a 2% peak overlap of a mean grain at 5 m/s
# (soft against rock, as DEM practice allows: it sets the time step, not the run-out). Grain and slip-plane
# friction 0.2 and a little rolling resistance for the rounded grains. With these the deposit matches the
# paper's Figure 6 (0.49 of the mass left on the slip plane, 2.3 m/s 4 s after failure; the stored
# reference, data/reference/README.md). Not yet as the paper asks: its grains have the soil's angle of
# repose; these, measured with dem.setup: repose (467 grains of the same sizes, shapes and contacts, 1.5 m
# slice), have 14.8 deg, below the soil's phi = 20 deg.
contact:
  normal: linear
  tangential: linear
  rolling: elastic_plastic
  friction: 0.2
  wall_friction: 0.2
  rolling_friction: 0.05
  restitution: 0.3
  reference_speed: 5.0
  target_overlap: 0.02
dem:
  time_step_fraction: 0.1
  rest_kinetic_energy_ratio: 1.0e-4
  rest_time: 0.25
  # The deposit is at rest once the kinetic energy has stayed below a thousandth of its peak for
  # rest_time (7.7 s after failure; paper: about 8 s). Waiting for the mean per grain to fall below
  # the ratio above as well waits for the last few detached grains creeping at the front (10.7 s):
  # 3 s more, which moved the deposit by less than a second packing of the same grains does
  # (profile RMS 0.07 m, run-out 0.74 m, fraction on the slip plane unchanged).
  rest_kinetic_energy_fraction: 1.0e-3
