#include "landslide/coupling/RunoutGround.hpp"

#include <algorithm>
#include <cmath>

namespace landslide::coupling {

double RunoutGround::heightAt(double x) const {
  if (x <= profile.front().x) return profile.front().y;
  for (std::size_t i = 1; i < profile.size(); ++i)
    if (x <= profile[i].x) {
      const double span = profile[i].x - profile[i - 1].x;
      const double t = span > 0 ? (x - profile[i - 1].x) / span : 0.0;
      return profile[i - 1].y + t * (profile[i].y - profile[i - 1].y);
    }
  return profile.back().y;
}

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
