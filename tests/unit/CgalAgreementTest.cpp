// Geometry where CGAL is the well-kept tool of the field, on the shapes the landslide uses: the mobilised
// region (Polygon2, whose inside test and boundary distance call CGAL since the hand-written ones were
// measured slower) against the elementary even-odd rule and segment distances, and our own wall mesh
// box-tree query and closest points (the DEM's wall contacts, which stay ours: 5.8x faster per grain,
// bench/CgalComparison.cpp) against CGAL's AABB tree and triangle distance.
#include <gtest/gtest.h>

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_2.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <list>
#include <random>
#include <set>

#include "landslide/coupling/GrainFill.hpp"
#include "landslide/coupling/MobilisedRegion.hpp"
#include "landslide/dem/TriangleMesh.hpp"

using namespace landslide;
using K = CGAL::Exact_predicates_inexact_constructions_kernel;

namespace {

// The shape of the default landslide's mobilised mass: the slope face from the crest exit down to the
// toe, closed by a circular arc below it (the slip surface), 240 vertices.
coupling::Polygon2 slideRegion() {
  std::vector<coupling::Point2> v;
  const double xc = 36.7, yc = 30.3, r = 30.7;
  const double a0 = std::atan2(10.0 - yc, 13.8 - xc), a1 = std::atan2(0.3 - yc, 34.9 - xc);
  for (int k = 0; k <= 200; ++k) {
    const double a = a0 + (a1 - a0) * k / 200.0;
    v.push_back({xc + r * std::cos(a), yc + r * std::sin(a)});
  }
  // Back up the face y = (35 - x) / 2, with the crest's flat top (y = 10) to the start.
  for (int k = 1; k < 39; ++k) {
    const double x = 34.9 - (34.9 - 15.0) * k / 38.0;
    v.push_back({x, std::min(10.0, 0.5 * (35.0 - x))});
  }
  return coupling::Polygon2(v);
}

}  // namespace

// The reference for Polygon2 (which calls CGAL) is the elementary rule, written out here: a point is
// inside when a ray from it crosses the ring an odd number of times, and its distance to the boundary
// is the least distance to the ring's segments. Away from the boundary the two must agree exactly; the
// area (Polygon2's own shoelace sum) against CGAL's.
TEST(CgalAgreement, RegionOnCgalAgreesWithTheEvenOddRuleAndSegmentDistances) {
  const coupling::Polygon2 region = slideRegion();
  const auto& v = region.vertices();
  auto evenOdd = [&](double x, double y) {
    bool in = false;
    for (std::size_t i = 0, j = v.size() - 1; i < v.size(); j = i++)
      if ((v[i].y > y) != (v[j].y > y) && x < (v[j].x - v[i].x) * (y - v[i].y) / (v[j].y - v[i].y) + v[i].x) in = !in;
    return in;
  };
  auto segmentDistance = [&](double x, double y) {
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0, j = v.size() - 1; i < v.size(); j = i++) {
      const double ex = v[i].x - v[j].x, ey = v[i].y - v[j].y;
      const double t = std::clamp(((x - v[j].x) * ex + (y - v[j].y) * ey) / (ex * ex + ey * ey), 0.0, 1.0);
      best = std::min(best, std::hypot(x - v[j].x - t * ex, y - v[j].y - t * ey));
    }
    return best;
  };
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> ux(region.xmin() - 1.0, region.xmax() + 1.0),
      uy(region.ymin() - 1.0, region.ymax() + 1.0);
  int inside = 0, disagree = 0;
  double worst = 0.0;
  for (int k = 0; k < 20000; ++k) {
    const double x = ux(rng), y = uy(rng);
    const double d = segmentDistance(x, y);
    worst = std::max(worst, std::abs(region.distanceToBoundary(x, y) - d));
    if (d < 1e-9) continue;  // on the boundary: either answer
    const bool in = evenOdd(x, y);
    inside += in;
    disagree += in != region.contains(x, y);
  }
  std::printf("region: %d of 20000 points inside, %d disagreements with the even-odd rule, worst distance "
              "difference %.2g m\n", inside, disagree, worst);
  EXPECT_GT(inside, 2000);
  EXPECT_EQ(disagree, 0);
  EXPECT_LT(worst, 1e-12);
  CGAL::Polygon_2<K> poly;
  for (const auto& p : v) poly.push_back(K::Point_2(p.x, p.y));
  ASSERT_TRUE(poly.is_simple());
  EXPECT_NEAR(region.area(), std::abs(CGAL::to_double(poly.area())), 1e-9 * region.area());
}

TEST(CgalAgreement, WallMeshQueryAndClosestPointsAgreeWithCgalsAabbTree) {
  // A run-out ground like the default landslide's, extruded over its slice as the DEM's wall mesh: the
  // crest, the failed slip plane (the circular arc, finely sampled as the slip surface is), the floor.
  std::vector<coupling::Point2> ring{{0, 10}};
  for (const auto& p : slideRegion().vertices())
    if (p.y < 0.5 * (35.0 - p.x) - 1e-9 || p.x > 34.8) ring.push_back(p);  // the arc's vertices
  ring.push_back({60, 0});
  const dem::TriangleMesh mesh = coupling::extrudeRing(ring, false, -1.5, 3.0);
  std::list<K::Triangle_3> tris;
  auto P = [](const Vec3& v) { return K::Point_3(v.x(), v.y(), v.z()); };
  for (const auto& t : mesh.triangles()) tris.emplace_back(P(t.v0), P(t.v1), P(t.v2));
  using Tree = CGAL::AABB_tree<CGAL::AABB_traits<K, CGAL::AABB_triangle_primitive<K, std::list<K::Triangle_3>::iterator>>>;
  Tree tree(tris.begin(), tris.end());
  tree.accelerate_distance_queries();
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> ux(-2, 62), uy(-2, 14), uz(-1.5, 1.5), ur(0.1, 1.0);
  double worst = 0.0;
  int missed = 0, queried = 0;
  std::vector<int> near;
  for (int k = 0; k < 5000; ++k) {
    const Vec3 c(ux(rng), uy(rng), uz(rng));
    // Closest point on the whole mesh: ours over every triangle, CGAL's from its tree.
    double ours = std::numeric_limits<double>::infinity();
    for (const auto& t : mesh.triangles()) ours = std::min(ours, (dem::closestPointOnTriangle(c, t) - c).norm());
    worst = std::max(worst, std::abs(ours - std::sqrt(tree.squared_distance(P(c)))));
    // Our box-tree query must return every triangle within the radius (CGAL's distance decides).
    const double r = ur(rng);
    mesh.query(c, r, near);
    const std::set<int> got(near.begin(), near.end());
    int idx = 0;
    for (const auto& t : tris) {
      if (CGAL::squared_distance(P(c), t) < r * r) {
        ++queried;
        missed += !got.count(idx);
      }
      ++idx;
    }
  }
  std::printf("wall mesh: %zu triangles; closest distance against CGAL's AABB tree: worst difference %.2g m; "
              "%d triangles within the query radius, %d missed by our query\n",
              mesh.triangles().size(), worst, queried, missed);
  EXPECT_LT(worst, 1e-12);
  EXPECT_GT(queried, 100);
  EXPECT_EQ(missed, 0);
}
