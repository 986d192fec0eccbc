#pragma once
// The soil region between a fixed base and a ground-surface polyline, and its particle discretisation:
// soil on a square lattice, a base below and walls at both ends, each `layers` thick. The surface runs
// left to right; a vertical face (a cliff, a column's side) is two points with the same x.
#include <utility>
#include <vector>

#include "landslide/Domain.hpp"
#include "landslide/sph/ParticleSet.hpp"

namespace landslide {

struct SlopeGeometry {
  std::vector<std::pair<double, double>> surface;  // (x, y), x never decreasing
  double base = 0.0;
  double width = 1.0;  // transverse thickness of a 3D slice

  // Linear interpolation, clamped at the ends; at a vertical face's x, the height of the first point there.
  double surfaceHeight(double x) const;
  double xMin() const { return surface.front().first; }
  double xMax() const { return surface.back().first; }
  // Slope height: highest minus lowest point of the surface.
  double slopeHeight() const;
  // Area (2D) of the soil region.
  double area() const;
};

struct Discretisation {
  double spacing = 0.5;
  int boundary_layers = 3;
  double density = 2000.0;
  ParticleKind base_wall = ParticleKind::FixedWall;  // no slip; RollerWall: free slip along the base
  ParticleKind end_walls = ParticleKind::RollerWall; // FixedWall: no-slip ends (a tank's walls)
  double wall_height = 0.0;  // end walls' height above the base; 0: the surface at each end + 2 spacings
  double wall_friction_angle = 0.0;  // deg, of FrictionWall walls (Coulomb mu = tan of it)
};

// The planes the wall particles line: the soil stays right of `left`, left of `right` and above
// `base`; an end wall stops at its top (above it the soil may pass).
struct WallPlanes {
  double left = 0.0, right = 0.0, base = 0.0;
  double left_top = 0.0, right_top = 0.0;
};
WallPlanes wallPlanes(const SlopeGeometry& g, const Discretisation& d);

// Fills `particles` (which must be empty). In 3D the slice width is rounded to a whole number of
// spacings; the width used is returned through `domain.width`.
void discretise(const SlopeGeometry& g, const Discretisation& d, Domain& domain, ParticleSet& particles);

}  // namespace landslide
