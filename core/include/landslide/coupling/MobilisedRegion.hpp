#pragma once
// The mobilised mass of a failed slope as a region of the x-y plane: bounded below by the slip surface
// and above by the free surface (paper, "SPH to DEM transition"). Plane strain, or a 3D slice seen in
// its x-y projection; the DEM slice extrudes it along z.
#include <memory>
#include <stdexcept>
#include <vector>

#include "landslide/coupling/ParticleCloud.hpp"
#include "landslide/coupling/SlipSurface.hpp"

namespace landslide::coupling {

// A hand-over that cannot be made (no slip surface, one that does not reach the free surface, an empty
// region, grains too large for it): the pipeline reports it as a clear error, never a crash.
class TransitionError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct CgalRing;  // CGAL's polygon of the ring (MobilisedRegion.cpp): CGAL stays out of this header

// A simple polygon. The inside test and the distance to the boundary are CGAL's (exact predicates, so
// a point on an edge is never misjudged; 2.7x faster than the hand-written ones they replaced,
// bench/CgalComparison.cpp).
class Polygon2 {
 public:
  Polygon2() = default;
  explicit Polygon2(std::vector<Point2> vertices);  // a closed ring; the last vertex joins the first
  const std::vector<Point2>& vertices() const { return v_; }
  double area() const;  // positive
  bool contains(double x, double y) const;  // strictly inside (on the boundary: false)
  double distanceToBoundary(double x, double y) const;
  double xmin() const, xmax() const, ymin() const, ymax() const;

 private:
  std::vector<Point2> v_;
  std::shared_ptr<const CgalRing> cgal_;  // immutable, shared by copies
};

// The region between `slip` and the free surface `ground`. An end of the slip surface must meet the
// free surface, or the base of the soil (`base`, within `tolerance`): elsewhere it throws
// TransitionError, as it does for a region of no area.
Polygon2 mobilisedRegion(const SlipSurface& slip, const HeightField& ground, double base, double tolerance);

}  // namespace landslide::coupling
