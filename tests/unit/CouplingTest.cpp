// The SPH->DEM hand-over arithmetic of core/coupling against closed forms: the mobilised region of a
// circular slip surface under a flat surface (a circular segment), refusals of slip surfaces that do
// not bound a mass, the grain fill (inside the region, overlaps within the DEM guard, the solid
// fraction asked for), and the velocity map (Shepard: a uniform field comes back exactly).
#include <gtest/gtest.h>

#include <cmath>

#include "landslide/coupling/GrainFill.hpp"
#include "landslide/coupling/MobilisedRegion.hpp"
#include "landslide/coupling/VelocityMap.hpp"

using namespace landslide;
using namespace landslide::coupling;

namespace {
HeightField flatGround(double y, double x0, double x1, double bin) {
  HeightField h;
  h.x0 = x0;
  h.bin = bin;
  h.top.assign(static_cast<std::size_t>((x1 - x0) / bin) + 1, y);
  return h;
}
// The arc of the circle (0, yc) radius r below the line y = 0, as a slip surface.
SlipSurface circularSlip(double yc, double r, int n) {
  SlipSurface s;
  s.found = true;
  const double half = std::acos(yc / r);  // angle from the downward vertical to the exit points
  for (int k = 0; k <= n; ++k) {
    const double a = -half + 2.0 * half * k / n;
    s.points.push_back({r * std::sin(a), yc - r * std::cos(a)});
  }
  s.points.front().y = s.points.back().y = 0.0;
  return s;
}
}  // namespace

TEST(MobilisedRegion, CircularSlipUnderFlatGroundIsTheCircularSegment) {
  const double yc = 6.0, r = 10.0;
  const SlipSurface s = circularSlip(yc, r, 400);
  const Polygon2 region = mobilisedRegion(s, flatGround(0.0, -20, 20, 0.05), -100.0, 0.01);
  const double theta = 2.0 * std::acos(yc / r);
  const double segment = 0.5 * r * r * (theta - std::sin(theta));
  EXPECT_NEAR(region.area(), segment, 1e-3 * segment);
  EXPECT_TRUE(region.contains(0.0, -1.0));
  EXPECT_FALSE(region.contains(0.0, 1.0));
  EXPECT_FALSE(region.contains(0.0, -4.5));  // below the circle's bottom at y = -4
}

TEST(MobilisedRegion, SlipSurfaceEndingInsideTheSoilIsRefused) {
  SlipSurface s = circularSlip(6.0, 10.0, 100);
  s.points.resize(60);  // ends part way up the arc, below the surface and above the base
  EXPECT_THROW(mobilisedRegion(s, flatGround(0.0, -20, 20, 0.05), -100.0, 0.01), TransitionError);
  SlipSurface none;
  EXPECT_THROW(mobilisedRegion(none, flatGround(0.0, -20, 20, 0.05), -100.0, 0.01), TransitionError);
}

TEST(GrainFill, FillsARegionInsideItsBoundaryToTheAskedSolidFraction) {
  // A 4 m x 2 m box, grains of the paper's shapes at twice the size of the default range for speed.
  const Polygon2 box({{0, 0}, {4, 0}, {4, 2}, {0, 2}});
  GrainFillSettings st;
  st.shapes.major_axis_min = 0.4;
  st.shapes.major_axis_max = 0.6;
  st.target_solid_fraction = 0.55;
  st.slice_thickness = 1.2;
  st.bulk_density = 2000.0;
  st.dem.contact.normal_stiffness = 2e6;
  st.dem.time_step_fraction = 0.1;
  const GrainFill f = fillRegion(box, st);
  ASSERT_GT(f.grains.size(), 50u);
  EXPECT_EQ(f.outside, 0u);
  EXPECT_LT(f.max_overlap_ratio, 0.25);  // the DEM guard's default limit
  EXPECT_NEAR(f.solid_fraction, st.target_solid_fraction, 0.05 * st.target_solid_fraction);
  for (std::size_t i = 0; i < f.grains.size(); ++i) {
    const Vec3& x = f.grains.position[i];
    EXPECT_GE(box.distanceToBoundary(x.x(), x.y()), 0.3 * f.grains.shape[i].equivalentRadius());
  }
}

TEST(GrainFill, GrainsLargerThanTheRegionAreRefused) {
  const Polygon2 thin({{0, 0}, {4, 0}, {4, 0.1}, {0, 0.1}});  // thinner than the smallest grain (0.175 m)
  GrainFillSettings st;
  st.slice_thickness = 1.5;
  EXPECT_THROW(fillRegion(thin, st), TransitionError);
}

TEST(VelocityMap, UniformFieldComesBackExactly) {
  ParticleCloud c;
  std::vector<Vec3> v;
  std::vector<std::size_t> all;
  for (int i = 0; i < 20; ++i)
    for (int j = 0; j < 10; ++j) {
      c.x.push_back(0.5 * i);
      c.y.push_back(0.5 * j);
      c.z.push_back(0.0);
      c.volume.push_back(0.25);
      c.mass.push_back(500.0);
      v.push_back(Vec3(1.5, -0.4, 0.0));
      all.push_back(all.size());
    }
  const std::vector<Vec3> pts = {Vec3(3.1, 2.2, 0.7), Vec3(0.1, 0.1, 0.0), Vec3(50, 50, 0)};
  const auto out = interpolateVelocity(c, v, all, 1.3, pts);
  for (const Vec3& u : out) EXPECT_NEAR((u - Vec3(1.5, -0.4, 0.0)).norm(), 0.0, 1e-12);
}
