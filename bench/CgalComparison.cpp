// Our geometry against CGAL's on the work the landslide gives it, per query (run alone: 1 thread):
//  - the grain fill's test of a lattice point: inside the mobilised region and its distance to the
//    boundary (Polygon2, which calls CGAL since the hand-written even-odd rule and hypot per edge took
//    1,869 ns a point against CGAL's 690 here, against CGAL's Polygon_2 called directly);
//  - the DEM's wall contact search: the triangles near a grain (TriangleMesh::query against CGAL's
//    AABB_tree::all_intersected_primitives on the grain's box) and the closest point on them. Ours stays:
//    its box tree with the closest-point test is 5.8x faster per grain on this mesh (310 against
//    1,790 ns), though it hands on more candidate triangles (boxes, not triangles, against the sphere).
// Prints ns per query for both and whether the answers agree (tests/unit/CgalAgreementTest.cpp
// asserts the agreement).
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_2.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <list>
#include <random>

#include "landslide/coupling/GrainFill.hpp"
#include "landslide/coupling/MobilisedRegion.hpp"
#include "landslide/dem/TriangleMesh.hpp"

using namespace landslide;
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Clock = std::chrono::steady_clock;

namespace {
double nsPer(Clock::time_point t0, int n) {
  return std::chrono::duration<double, std::nano>(Clock::now() - t0).count() / n;
}
// A circular segment of radius 30 m cut at depth 3 m, sampled like a slip surface (n vertices).
std::vector<coupling::Point2> segmentRing(int n) {
  std::vector<coupling::Point2> v;
  const double r = 30.0, half = std::acos((r - 3.0) / r);
  for (int k = 0; k <= n; ++k) {
    const double a = -half + 2.0 * half * k / n;
    v.push_back({r * std::sin(a), r - 3.0 - r * std::cos(a)});
  }
  return v;
}
}  // namespace

int main() {
  // 1. The fill's lattice test.
  const auto ring = segmentRing(240);
  const coupling::Polygon2 region(ring);
  CGAL::Polygon_2<K> poly;
  for (const auto& p : ring) poly.push_back(K::Point_2(p.x, p.y));
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> ux(region.xmin(), region.xmax()), uy(region.ymin(), region.ymax());
  const int n = 200000;
  std::vector<std::pair<double, double>> pts(n);
  for (auto& q : pts) q = {ux(rng), uy(rng)};
  double sink = 0.0;
  auto t0 = Clock::now();
  for (const auto& [x, y] : pts) sink += region.contains(x, y) ? region.distanceToBoundary(x, y) : 0.0;
  const double ours_fill = nsPer(t0, n);
  double sink2 = 0.0;
  t0 = Clock::now();
  for (const auto& [x, y] : pts) {
    const K::Point_2 q(x, y);
    if (poly.bounded_side(q) != CGAL::ON_BOUNDED_SIDE) continue;
    double d2 = 1e300;
    for (auto e = poly.edges_begin(); e != poly.edges_end(); ++e) d2 = std::min(d2, CGAL::squared_distance(q, *e));
    sink2 += std::sqrt(d2);
  }
  const double cgal_fill = nsPer(t0, n);
  std::printf("fill test (inside + boundary distance, %zu-vertex region): Polygon2 %.0f ns, CGAL direct %.0f ns per point; "
              "sums agree to %.2g\n", ring.size(), ours_fill, cgal_fill, std::abs(sink - sink2) / sink);

  // 2. The wall contact search on the extruded ring.
  const dem::TriangleMesh mesh = coupling::extrudeRing(ring, false, -1.5, 3.0);
  std::list<K::Triangle_3> tris;
  auto P = [](const Vec3& v) { return K::Point_3(v.x(), v.y(), v.z()); };
  for (const auto& t : mesh.triangles()) tris.emplace_back(P(t.v0), P(t.v1), P(t.v2));
  using Tree = CGAL::AABB_tree<CGAL::AABB_traits<K, CGAL::AABB_triangle_primitive<K, std::list<K::Triangle_3>::iterator>>>;
  Tree tree(tris.begin(), tris.end());
  tree.build();
  // Grains of radius 0.25 m near the surface (within 0.5 m of it), as in a run-out.
  std::vector<Vec3> centres;
  std::uniform_real_distribution<double> ua(0.0, 1.0), uz(-1.5, 1.5), ud(-0.5, 0.5);
  while (centres.size() < 100000) {
    const auto& a = ring[static_cast<std::size_t>(ua(rng) * (ring.size() - 1))];
    centres.emplace_back(a.x, a.y + ud(rng), uz(rng));
  }
  const double r = 0.25;
  std::vector<int> near;
  std::size_t found_ours = 0, found_cgal = 0;
  t0 = Clock::now();
  for (const auto& c : centres) {
    mesh.query(c, r, near);
    for (int k : near) sink += (dem::closestPointOnTriangle(c, mesh.triangles()[k]) - c).squaredNorm();
    found_ours += near.size();
  }
  const double ours_mesh = nsPer(t0, static_cast<int>(centres.size()));
  std::vector<Tree::Primitive_id> hits;
  t0 = Clock::now();
  for (const auto& c : centres) {
    hits.clear();
    const CGAL::Bbox_3 box(c.x() - r, c.y() - r, c.z() - r, c.x() + r, c.y() + r, c.z() + r);
    tree.all_intersected_primitives(box, std::back_inserter(hits));
    for (const auto& h : hits) sink2 += CGAL::squared_distance(P(c), *h);
    found_cgal += hits.size();
  }
  const double cgal_mesh = nsPer(t0, static_cast<int>(centres.size()));
  std::printf("wall search (%zu triangles, grains of r = %.2f m near the surface): ours %.0f ns, CGAL AABB tree "
              "%.0f ns per grain; triangles found: ours %zu, CGAL %zu\n",
              mesh.triangles().size(), r, ours_mesh, cgal_mesh, found_ours, found_cgal);
  return sink > 0 && sink2 > 0 ? 0 : 1;
}
