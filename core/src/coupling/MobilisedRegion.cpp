#include "landslide/coupling/MobilisedRegion.hpp"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_2.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace landslide::coupling {

using CgalKernel = CGAL::Exact_predicates_inexact_constructions_kernel;

struct CgalRing {
  CGAL::Polygon_2<CgalKernel> polygon;
};

Polygon2::Polygon2(std::vector<Point2> vertices) : v_(std::move(vertices)) {
  auto ring = std::make_shared<CgalRing>();
  for (const Point2& p : v_) ring->polygon.push_back(CgalKernel::Point_2(p.x, p.y));
  cgal_ = std::move(ring);
}

double Polygon2::area() const {
  double a = 0.0;
  for (std::size_t i = 0, j = v_.size() - 1; i < v_.size(); j = i++) a += v_[j].x * v_[i].y - v_[i].x * v_[j].y;
  return 0.5 * std::abs(a);
}

bool Polygon2::contains(double x, double y) const {
  if (!cgal_ || v_.size() < 3) return false;
  // The free function: the member asserts a simple polygon (in builds without NDEBUG, at every call),
  // while a region's ring may touch itself where the slip surface meets the ground; the crossing count
  // with exact predicates is what the test needs.
  const auto& P = cgal_->polygon;
  return CGAL::bounded_side_2(P.vertices_begin(), P.vertices_end(), CgalKernel::Point_2(x, y), CgalKernel()) ==
         CGAL::ON_BOUNDED_SIDE;
}

double Polygon2::distanceToBoundary(double x, double y) const {
  double best = std::numeric_limits<double>::infinity();
  if (!cgal_) return best;
  const CgalKernel::Point_2 q(x, y);
  for (auto e = cgal_->polygon.edges_begin(); e != cgal_->polygon.edges_end(); ++e)
    best = std::min(best, CGAL::squared_distance(q, *e));
  return std::sqrt(best);
}

double Polygon2::xmin() const {
  return std::min_element(v_.begin(), v_.end(), [](auto& a, auto& b) { return a.x < b.x; })->x;
}
double Polygon2::xmax() const {
  return std::max_element(v_.begin(), v_.end(), [](auto& a, auto& b) { return a.x < b.x; })->x;
}
double Polygon2::ymin() const {
  return std::min_element(v_.begin(), v_.end(), [](auto& a, auto& b) { return a.y < b.y; })->y;
}
double Polygon2::ymax() const {
  return std::max_element(v_.begin(), v_.end(), [](auto& a, auto& b) { return a.y < b.y; })->y;
}

Polygon2 mobilisedRegion(const SlipSurface& slip, const HeightField& ground, double base, double tolerance) {
  if (!slip.found || slip.points.size() < 2)
    throw TransitionError("no slip surface was found at failure, so there is no mobilised mass to hand over");
  auto endMeetsGround = [&](const Point2& p) {
    return std::abs(ground.at(p.x) - p.y) <= tolerance || p.y - base <= tolerance;
  };
  for (const Point2* end : {&slip.points.front(), &slip.points.back()})
    if (!endMeetsGround(*end))
      throw TransitionError("the slip surface ends at (" + std::to_string(end->x) + ", " + std::to_string(end->y) +
                            ") m, " + std::to_string(ground.at(end->x) - end->y) +
                            " m below the free surface and above the base: it does not reach the free surface, "
                            "so the mobilised mass is not bounded");
  std::vector<Point2> ring(slip.points.begin(), slip.points.end());
  // Back along the free surface, from the lower exit to the upper one, one bin at a time.
  const double x0 = slip.points.front().x, x1 = slip.points.back().x;
  const double step = ground.bin;
  const int n = std::max(1, static_cast<int>(std::ceil((x1 - x0) / step)));
  for (int k = 0; k <= n; ++k) {
    const double x = x1 - (x1 - x0) * k / n;
    ring.push_back({x, std::max(ground.at(x), slip.heightAt(x))});
  }
  Polygon2 region(std::move(ring));
  if (!(region.area() > 1e-6 * (x1 - x0) * (x1 - x0)))
    throw TransitionError("the region between the slip surface and the free surface is empty");
  return region;
}

}  // namespace landslide::coupling
