#include "landslide/coupling/RunoutGround.hpp"

#include <algorithm>
#include <cmath>

namespace landslide::coupling {

double RunoutGround::heightAt(double x) const { return polylineHeightAt(profile, x); }

RunoutGround runoutGround(const SlipSurface& slip, const HeightField& ground, double base, double floor_end) {
  RunoutGround g;
  g.upper_exit_x = slip.points.front().x;
  g.lower_exit_x = slip.points.back().x;
  const double step = ground.bin;
  auto push = [&](double x, double y) {
    if (g.profile.empty() || x > g.profile.back().x + 1e-9) g.profile.push_back({x, y});
  };
  for (double x = ground.xmin(); x < g.upper_exit_x - 0.5 * step; x += step) push(x, ground.at(x));
  for (const Point2& p : slip.points) push(p.x, p.y);
  for (double x = g.lower_exit_x + step; x < ground.xmax(); x += step) push(x, std::max(base, ground.at(x)));
  // The floor: flat at the last ground level (at least the base) out to floor_end.
  const double floor_y = std::max(base, g.profile.back().y);
  g.floor_end_x = std::max(floor_end, g.profile.back().x + step);
  push(g.floor_end_x, floor_y);
  return g;
}

}  // namespace landslide::coupling
