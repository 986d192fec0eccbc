# Griffiths & Lane (1999), "Slope stability analysis by finite elements", example 1:
# 2:1 slope, H = 10 m, phi = 20 deg, c = 10 kPa, gamma = 20 kN/m^3, foundation at toe level.
# Bishop's simplified method gives F = 1.38 (their FE strength reduction: about 1.4).
name: "Griffiths & Lane (1999) example 1"
dimension: 2
geometry:
  surface: [[0, 10], [20, 10], [40, 0], [70, 0]]
  base: 0
material:
  density: 2038.7   # gamma = rho g = 20.0 kN/m^3
  cohesion: 10000
  friction_angle: 20
loading:
  gravity: 9.81
