#pragma once
// A soil particle cloud as the SPH->DEM hand-over sees it (positions, volumes, masses), from the live
// solver or from a snapshot, and its ground surface as a height field. No VTK: the filters and the
// pipeline share this arithmetic.
#include <vector>

namespace landslide::coupling {

struct ParticleCloud {
  std::vector<double> x, y, z;
  std::vector<double> volume;  // mass / density (per metre of width in plane strain)
  std::vector<double> mass;
  bool planar = true;          // all z equal: plane strain
  double zmin = 0.0, zmax = 0.0;
  std::size_t size() const { return x.size(); }
  // Sets planar, zmin and zmax from z.
  void updateExtent();
};

// The ground surface of the cloud on bins of width `bin` from `x0`: the highest particle of each bin
// plus half a spacing; empty bins are interpolated from their neighbours.
struct HeightField {
  double x0 = 0.0, bin = 1.0;
  std::vector<double> top;
  double at(double x) const;  // linear interpolation between bin centres, clamped at the ends
  double xmin() const { return x0; }
  double xmax() const { return x0 + bin * static_cast<double>(top.size()); }
};
HeightField groundSurface(const ParticleCloud& cloud, double bin, double spacing);

// sqrt(mean volume) in plane strain, cbrt in 3D.
double estimateSpacing(const ParticleCloud& cloud);

}  // namespace landslide::coupling
