// The SPH->DEM hand-over arithmetic of core/coupling against closed forms: the mobilised region of a
// circular slip surface under a flat surface (a circular segment), refusals of slip surfaces that do
// not bound a mass, the grain fill (inside the region, overlaps within the DEM guard, the solid
// fraction asked for), the velocity map (Shepard: a uniform field comes back exactly), and the heap and bed
// measures of the DEM set-ups on lattices of known slope and packing.
#include <gtest/gtest.h>

#include <cmath>

#include "landslide/coupling/DepositMeasures.hpp"
#include "landslide/coupling/GrainFill.hpp"
#include "landslide/coupling/HeapMeasures.hpp"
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

namespace {
// Spheres of diameter d on a simple-cubic lattice (solid fraction pi/6) under the line
// y = H - tan(theta) x, against a back wall at x = 0, in a slice of 4 d.
landslide::dem::DemParticles latticeHeap(double d, double H, double theta_deg) {
  landslide::dem::DemParticles p;
  const double t = std::tan(theta_deg * M_PI / 180.0);
  for (int i = 0; (i + 0.5) * d < H / t; ++i)
    for (int j = 0; (j + 1.0) * d < H - t * (i + 0.5) * d; ++j)
      for (int k = 0; k < 4; ++k)
        p.add(landslide::dem::SuperQuadric::sphere(0.5 * d), 2500.0, Vec3((i + 0.5) * d, (j + 0.5) * d, (k + 0.5) * d));
  return p;
}
}  // namespace

TEST(HeapMeasures, LatticeHeapGivesBackItsSlopeAndPackingFraction) {
  // The heap's surface steps with the lattice (up to a grain), so the fitted angle is good to about a
  // grain over the fitted length; the solid fraction of the simple-cubic lattice is pi/6 = 0.524.
  const double d = 0.01;
  for (double theta : {20.0, 30.0}) {
    const HeapMeasures m = measureHeap(latticeHeap(d, 0.2, theta), d, 4 * d);
    ASSERT_TRUE(m.angle_deg.has_value());
    ASSERT_TRUE(m.solid_fraction.has_value());
    std::printf("lattice heap at %.0f deg: measured %.2f deg over %d columns, solid fraction %.3f\n", theta,
                *m.angle_deg, m.fit_columns, *m.solid_fraction);
    EXPECT_NEAR(*m.angle_deg, theta, 1.0);
    EXPECT_NEAR(*m.solid_fraction, M_PI / 6.0, 0.04);
    EXPECT_NEAR(*m.toe, 0.2 / std::tan(theta * M_PI / 180.0), 2.0 * d);
  }
  // Too few columns to fit: no angle, no fraction.
  const HeapMeasures tiny = measureHeap(latticeHeap(d, 0.02, 30.0), d, 4 * d);
  EXPECT_FALSE(tiny.angle_deg.has_value());
}

TEST(HeapMeasures, BedSolidFractionOfASimpleCubicLatticeIsPiOverSix) {
  landslide::dem::DemParticles p;
  const double d = 0.01;
  for (int i = 0; i < 10; ++i)
    for (int j = 0; j < 20; ++j)
      for (int k = 0; k < 4; ++k)
        p.add(landslide::dem::SuperQuadric::sphere(0.5 * d), 2500.0, Vec3((i + 0.5) * d, (j + 0.5) * d, (k + 0.5) * d));
  // The middle layer (0.2 to 0.8 of 0.2 m) holds 12 whole lattice rows: exactly pi/6.
  EXPECT_NEAR(bedSolidFraction(p, 10 * d, 4 * d), M_PI / 6.0, 1e-9);
}

TEST(ColumnCollapseLaws, LubeAndLajeunesseAsQuoted) {
  EXPECT_NEAR(lubeRunout(1.0), 1.2, 1e-12);
  EXPECT_NEAR(lubeRunout(3.0), 1.9 * std::pow(3.0, 2.0 / 3.0), 1e-12);
  EXPECT_NEAR(*lajeunesseRunout(1.0), 1.2, 1e-12);
  EXPECT_FALSE(lajeunesseRunout(2.0).has_value());  // transitional
  EXPECT_NEAR(*lajeunesseRunout(3.0), 1.9 * std::pow(3.0, 2.0 / 3.0), 1e-12);
}

// The deposit front by the solid thickness of bins two sizes wide: a layer three grains thick from
// x = 0 to 1 m with a sparse tail of single grains every 1.5 d beyond it ends at the layer's end, in a
// slice 4 grains thick as in one 20 grains thick (five times the grains a bin, in the tail too); the rule
// on the gaps along x it replaces took that tail (gaps of half a grain) for deposit. A sheet one SPH
// particle thick counts.
TEST(DepositFront, EndsWhereTheDepositThinsBelowAQuarterGrainWhateverTheSliceThickness) {
  const double d = 0.01, v = M_PI / 6.0 * d * d * d;
  auto deposit = [&](int across) {
    const double slice = across * d;
    std::vector<coupling::FrontBody> b;
    for (double x = 0.5 * d; x < 1.0; x += d)
      for (int layer = 0; layer < 3; ++layer)
        for (int k = 0; k < across; ++k) b.push_back({x - 0.5 * d, x + 0.5 * d, v});
    for (double x = 1.0 + d; x < 1.5; x += 1.5 * d)
      for (int k = 0; k < across; k += 4) b.push_back({x - 0.5 * d, x + 0.5 * d, v});  // one grain a 4 d of width
    return coupling::depositFront(b, d, slice);
  };
  const coupling::DepositFront thin = deposit(4), thick = deposit(20);
  EXPECT_NEAR(thin.x, 1.0, 2.0 * d);
  EXPECT_NEAR(thick.x, 1.0, 2.0 * d);
  EXPECT_GT(thick.detached, 100u);
  // An SPH sheet one particle (dx) thick in plane strain (volume dx^2 per metre) is deposit.
  const double dx = 0.005;
  std::vector<coupling::FrontBody> sheet;
  for (double x = 0.5 * dx; x < 0.3; x += dx) sheet.push_back({x - 0.5 * dx, x + 0.5 * dx, dx * dx});
  EXPECT_NEAR(coupling::depositFront(sheet, dx, 1.0).x, 0.3, dx);
}

// runout.front_thickness: a continuum's deposit four particles thick to x = 0.2 m with a sheet one particle
// thick beyond it to 0.3 m. The quarter-spacing rule takes the sheet for deposit; a thinnest deposit of
// two spacings ends the front where the thick part does, and counts the sheet's particles as detached;
// a thickness under the quarter spacing changes nothing.
TEST(DepositFront, AThinnestDepositInMetresLeavesOutASheetThinnerThanIt) {
  const double dx = 0.005;
  std::vector<coupling::FrontBody> b;
  for (double x = 0.5 * dx; x < 0.2; x += dx)
    for (int layer = 0; layer < 4; ++layer) b.push_back({x - 0.5 * dx, x + 0.5 * dx, dx * dx});
  std::size_t sheet = 0;
  for (double x = 0.2 + 0.5 * dx; x < 0.3; x += dx, ++sheet) b.push_back({x - 0.5 * dx, x + 0.5 * dx, dx * dx});
  EXPECT_NEAR(coupling::depositFront(b, dx, 1.0).x, 0.3, dx);
  EXPECT_NEAR(coupling::depositFront(b, dx, 1.0, 0.1 * dx).x, 0.3, dx);
  const coupling::DepositFront f = coupling::depositFront(b, dx, 1.0, 2.0 * dx);
  EXPECT_NEAR(f.x, 0.2, dx);
  EXPECT_NEAR(f.thickness, 2.0 * dx, 1e-15);  // what summary.json reports as front_thickness_m
  EXPECT_NEAR(static_cast<double>(f.detached), static_cast<double>(sheet), 2.0);
  EXPECT_NEAR(coupling::frontThickness(dx, 0.0), 0.25 * dx, 1e-15);
  EXPECT_NEAR(coupling::frontThickness(dx, 2.0 * dx), 2.0 * dx, 1e-15);
}
