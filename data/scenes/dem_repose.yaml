# Angle of repose (DEM, quasi-2D periodic slice): a column of width L0 and height H0 settles behind a
# gate, the gate is lifted slowly (repose.gate_speed; default 0.2 sqrt(g d)) so the column drains into a
# heap against the back wall, and the grains come to rest. summary.json gets
# repose {angle_deg, solid_fraction}: a least-squares line through the heap's free surface between 15% and
# 85% of the way from the back wall to the toe, and the solid fraction of the heap's interior.
name: "angle of repose: slowly lifted gate, spheres with rolling resistance"
solver: dem
dem:
  setup: repose
  slice_thickness: 0.03
column:
  width: 0.1
  height: 0.2
  floor_length: 0.6
particles:
  shape: sphere
  diameter: 0.01
  size_spread: 0.1
  density: 2500
contact:
  normal: linear
  tangential: linear
  rolling: elastic_plastic
  friction: 0.5
  wall_friction: 0.5
  rolling_friction: 0.1
  restitution: 0.5
time:
  end: 20.0
output:
  interval: 0.1
