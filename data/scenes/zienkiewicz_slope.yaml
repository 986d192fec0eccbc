# The reference slope of Zienkiewicz, Humpheson & Lewis (1975) as used by Lemiale, Mead & Cleary:
# 10 m high, 2:1 (horizontal:vertical) face, on a base at the toe level, plane strain.
# Zienkiewicz et al. found it unstable below a cohesion of about 3 kPa; the paper brackets 3-4 kPa.
name: "Zienkiewicz et al. (1975) 2:1 slope, 10 m"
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
