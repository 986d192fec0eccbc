#include "landslide/coupling/FailureLine.hpp"

#include <cmath>
#include <limits>

namespace landslide::coupling {

FailureLine measureFailureLine(const std::vector<Vec3>& position, const std::vector<double>& plastic_strain,
                               double spacing, double base, double height, double threshold) {
  FailureLine line;
  const double y_lo = base + 0.15 * height, y_hi = base + 0.85 * height;
  const int rows = static_cast<int>(std::floor((y_hi - y_lo) / spacing));
  std::vector<double> back(static_cast<std::size_t>(std::max(rows, 0)), std::numeric_limits<double>::infinity());
  for (std::size_t a = 0; a < position.size(); ++a) {
    if (plastic_strain[a] < threshold) continue;
    const int r = static_cast<int>(std::floor((position[a].y() - y_lo) / spacing));
    if (r < 0 || r >= rows) continue;
    back[r] = std::min(back[r], position[a].x());
  }
  // x = c + s (y - base): least squares over the rows that have a yielded particle.
  double n = 0, sy = 0, sx = 0, syy = 0, sxy = 0;
  for (int r = 0; r < rows; ++r) {
    if (!std::isfinite(back[r])) continue;
    const double y = y_lo + (r + 0.5) * spacing - base, x = back[r];
    n += 1, sy += y, sx += x, syy += y * y, sxy += x * y;
  }
  line.rows = static_cast<int>(n);
  if (n < 4) return line;
  const double slope = (n * sxy - sx * sy) / (n * syy - sy * sy);
  const double c = (sx - slope * sy) / n;
  double ss = 0;
  for (int r = 0; r < rows; ++r) {
    if (!std::isfinite(back[r])) continue;
    const double y = y_lo + (r + 0.5) * spacing - base;
    ss += std::pow(back[r] - (c + slope * y), 2);
  }
  line.found = true;
  line.toe_x = c;
  line.rms = std::sqrt(ss / n);
  line.angle_deg = std::atan2(1.0, -slope) * 180.0 / M_PI;
  return line;
}

}  // namespace landslide::coupling
