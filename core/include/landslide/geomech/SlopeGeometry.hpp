#pragma once
// The soil region between a fixed base and a ground-surface polyline, and its particle discretisation:
// soil on a square lattice, a fixed base below and roller walls at both ends, each `layers` thick.
#include <utility>
#include <vector>

#include "landslide/Domain.hpp"
#include "landslide/sph/ParticleSet.hpp"

namespace landslide {

struct SlopeGeometry {
  std::vector<std::pair<double, double>> surface;  // (x, y), strictly increasing x
  double base = 0.0;
  double width = 1.0;  // transverse thickness of a 3D slice

  double surfaceHeight(double x) const;  // linear interpolation, clamped at the ends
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
};

// Fills `particles` (which must be empty). In 3D the slice width is rounded to a whole number of
// spacings; the width used is returned through `domain.width`.
void discretise(const SlopeGeometry& g, const Discretisation& d, Domain& domain, ParticleSet& particles);

}  // namespace landslide
