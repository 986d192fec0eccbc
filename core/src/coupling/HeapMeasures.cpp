#include "landslide/coupling/HeapMeasures.hpp"

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

#include "landslide/coupling/DepositMeasures.hpp"

namespace landslide::coupling {

HeapMeasures measureHeap(const dem::DemParticles& p, double d, double slice) {
  HeapMeasures m;
  m.front = depositFront(p, d, slice).x;
  const int bins = std::max(1, static_cast<int>(std::ceil(m.front / d)));
  std::vector<double> top(bins, 0.0);
  for (std::size_t i = 0; i < p.size(); ++i) {
    const int b = static_cast<int>(std::floor(p.position[i].x() / d));
    if (b >= 0 && b < bins) top[b] = std::max(top[b], topOf(p, i));
  }
  m.apex_height = *std::max_element(top.begin(), top.end());
  std::vector<std::pair<double, double>> used;  // (x, surface) of the fitted columns
  for (int b = 0; b < bins; ++b)
    if (top[b] >= 0.2 * m.apex_height && top[b] <= 0.8 * m.apex_height) used.emplace_back((b + 0.5) * d, top[b]);
  const int n = static_cast<int>(used.size());
  m.fit_columns = n;
  if (n < 3) return m;
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (const auto& [x, y] : used) sx += x, sy += y, sxx += x * x, sxy += x * y;
  const double slope = (n * sxy - sx * sy) / (n * sxx - sx * sx), icpt = (sy - slope * sx) / n;
  double rss = 0.0;
  for (const auto& [x, y] : used) rss += std::pow(y - (icpt + slope * x), 2);
  const double x0 = used.front().first - 0.5 * d, x1 = used.back().first + 0.5 * d;
  double vol = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Vec3& c = p.position[i];
    if (c.x() >= x0 && c.x() <= x1 && c.y() > d && c.y() < icpt + slope * c.x() - d) vol += p.shape[i].volume();
  }
  auto height = [&](double x) { return std::max(0.0, icpt + slope * x - 2.0 * d); };
  const double area = 0.5 * (height(x0) + height(x1)) * (x1 - x0);
  m.angle_deg = std::atan(-slope) * 180.0 / M_PI;
  m.fit_rms = std::sqrt(rss / n);
  m.toe = slope < 0.0 ? -icpt / slope : m.front;  // where the fitted line meets the floor
  if (area > 0.0) m.solid_fraction = vol / (area * slice);
  return m;
}

double bedSolidFraction(const dem::DemParticles& p, double width, double slice) {
  const double bed = highestTop(p);
  const double lo = 0.2 * bed, hi = 0.8 * bed;
  double vol = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.position[i].y() > lo && p.position[i].y() < hi) vol += p.shape[i].volume();
  return vol / (width * (hi - lo) * slice);
}

double lubeRunout(double a) { return a < 2.3 ? 1.2 * a : 1.9 * std::pow(a, 2.0 / 3.0); }

std::optional<double> lajeunesseRunout(double a) {
  if (a < 1.8) return 1.2 * a;
  if (a > 2.8) return 1.9 * std::pow(a, 2.0 / 3.0);
  return std::nullopt;
}

std::optional<double> nguyenRunoutRatio(double a) {
  if (!(a > 0.65)) return std::nullopt;
  return 4.30 * std::pow(a, 0.72);
}

std::optional<double> nguyenHeightRatio(double a) {
  if (!(a > 0.65)) return std::nullopt;
  return 1.42 * std::pow(a, 2.0 / 3.0);
}

}  // namespace landslide::coupling
