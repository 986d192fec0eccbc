#pragma once
// The slip surface along the band of highest plastic shear strain rate, and the mass above it (paper,
// "Failure detection and slip surface estimation", Figure 5a). The field is smoothed over the
// smoothing radius; particles within `surface_exclusion` spacings of the free surface are left out
// (they yield in tension, the thin band on top of Figure 3b). The band is where the smoothed field is
// at least `band_fraction` of its peak; a circle (or, if flatter, a line) is fitted to it, weighted by
// the field, and the band's mid-surface is the weighted mean offset from that curve along its length
// (averaged over `mid_surface_window` spacings either side: the particles of one spacing's bin sit on
// the lattice, and their mean offset jumps by a fraction of a spacing from bin to bin), clipped to the soil and extended along the fitted curve to the free surface at both ends.
// vtkLandslideSlipSurface is a thin VTK wrapper of this; the SPH->DEM transition calls it directly.
#include <cstddef>
#include <limits>
#include <vector>

#include "landslide/coupling/ParticleCloud.hpp"

namespace landslide::coupling {

struct SlipSurfaceSettings {
  double minimum_value = 0.01;   // no slip surface below this peak of the smoothed field (1/s)
  double band_fraction = 0.3;
  double surface_exclusion = 2.0;  // spacings below the free surface left out of the band
  double mid_surface_window = 2.0; // spacings either side over which the band's mean offset is averaged
  double spacing = 0.0;            // m; 0: estimated from the volumes
  double smoothing_radius = 0.0;   // m; 0: 1.3 spacings
};

struct Point2 {
  double x = 0.0, y = 0.0;
};

// y(x) of a polyline with increasing x: linear between points, clamped beyond its ends.
double polylineHeightAt(const std::vector<Point2>& points, double x);

struct SlipSurface {
  bool found = false;
  std::vector<Point2> points;  // x increasing, from one exit at the free surface to the other
  bool reaches_free_surface = false;  // both ends end on the free surface (not on the base or the side)
  double max_depth = 0.0, length = 0.0;
  double mobilised_volume = 0.0;  // sum of the particle volumes above it (per metre in plane strain)
  double mobilised_mass = 0.0;
  double peak_value = 0.0;
  bool circle = false;
  double xc = std::numeric_limits<double>::quiet_NaN(), yc = xc, radius = xc;
  double spacing = 0.0;
  std::vector<std::size_t> mobilised;  // indices of the particles above it
  // The surface as y(x) (linear between points; clamped beyond its ends).
  double heightAt(double x) const;
};

// Where an end of the slip surface stops on the base of the soil (the fitted circle would dip below
// it), the surface follows the base until the free surface meets it (the toe), as limit equilibrium
// takes it (LimitEquilibrium); the mobilised particles are found again. `tolerance` about a spacing.
void followBase(SlipSurface& slip, const ParticleCloud& cloud, const HeightField& ground, double base,
                double tolerance);

SlipSurface findSlipSurface(const ParticleCloud& cloud, const std::vector<double>& field,
                            const SlipSurfaceSettings& settings);

}  // namespace landslide::coupling
