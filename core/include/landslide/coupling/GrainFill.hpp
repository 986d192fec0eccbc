#pragma once
// Fills the mobilised region with densely packed super-quadric grains (paper: "the volume between these
// two surfaces is filled with densely packed discrete particles" whose shape and size match the soil).
// Method: grains shrunk to fit a jittered cubic lattice inside the region (a periodic slice along z),
// then grown back to full size in small stages while a frictionless, gravity-free DEM relaxes their
// overlaps, the region's boundary acting as a temporary wall (radius growth, as in DEM packing practice).
// The solid density is the bulk density divided by the solid fraction reached, so the grains carry the
// mobilised mass.
#include <cstddef>
#include <random>

#include "landslide/coupling/MobilisedRegion.hpp"
#include "landslide/dem/DemParticles.hpp"
#include "landslide/dem/DemSolver.hpp"

namespace landslide::coupling {

// Major axis 2a uniform in [major_min, major_max]; b/a and c/a uniform in their ranges; one blockiness.
struct GrainShapeDistribution {
  double major_axis_min = 0.25, major_axis_max = 0.50;  // m (paper)
  double aspect_b_min = 0.8, aspect_b_max = 0.9;         // paper: 0.7-0.8 and 0.8-0.9
  double aspect_c_min = 0.7, aspect_c_max = 0.8;
  double blockiness = 2.0;
  dem::SuperQuadric draw(std::mt19937& rng) const;
  double meanVolume() const;  // of the distribution, in closed form
  double meanEquivalentDiameter() const;  // of the sphere of the mean volume
  double largestBoundingRadius() const { return 0.5 * major_axis_max; }
};

struct GrainFillSettings {
  GrainShapeDistribution shapes;
  double target_solid_fraction = 0.6;
  double slice_thickness = 1.5;   // m, periodic along z from 0
  double bulk_density = 2000.0;   // kg/m^3 of the soil
  unsigned seed = 1;
  dem::DemSettings dem;           // contact laws and stiffness; friction and gravity are switched off here
  int growth_stages = 30;
  int steps_per_stage = 60;
};

struct GrainFill {
  dem::DemParticles grains;
  double region_area = 0.0, region_volume = 0.0;  // m^2 in x-y, m^3 in the slice
  double solid_fraction = 0.0;                    // grain volume / region volume
  double solid_density = 0.0;
  double mass = 0.0;
  double max_overlap_ratio = 0.0;   // largest overlap / equivalent radius at the end of the fill
  std::size_t outside = 0;          // grains whose centre left the region (0 expected)
  double lattice_pitch = 0.0;
  std::uint64_t steps = 0;
};

// Throws TransitionError when the region cannot hold a grain of the distribution.
GrainFill fillRegion(const Polygon2& region, const GrainFillSettings& settings);

// The region's boundary extruded along z over [z0, z1] as a triangle mesh (a temporary wall).
dem::TriangleMesh extrudeRing(const std::vector<Point2>& ring, bool closed, double z0, double z1);

}  // namespace landslide::coupling
