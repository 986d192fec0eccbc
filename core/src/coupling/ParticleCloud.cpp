#include "landslide/coupling/ParticleCloud.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace landslide::coupling {

void ParticleCloud::updateExtent() {
  if (z.empty()) return;
  const auto [lo, hi] = std::minmax_element(z.begin(), z.end());
  zmin = *lo;
  zmax = *hi;
  planar = zmax - zmin < 1e-9;
}

double HeightField::at(double x) const {
  if (top.empty()) return 0.0;
  const double u = (x - x0) / bin - 0.5;
  if (u <= 0.0) return top.front();
  const std::size_t i = static_cast<std::size_t>(u);
  if (i + 1 >= top.size()) return top.back();
  const double f = u - static_cast<double>(i);
  return (1.0 - f) * top[i] + f * top[i + 1];
}

HeightField groundSurface(const ParticleCloud& cloud, double bin, double spacing) {
  HeightField h;
  if (cloud.x.empty()) return h;
  const auto [xlo, xhi] = std::minmax_element(cloud.x.begin(), cloud.x.end());
  h.x0 = *xlo - 0.5 * spacing;
  h.bin = bin;
  const std::size_t nb = static_cast<std::size_t>(std::ceil((*xhi + 0.5 * spacing - h.x0) / bin)) + 1;
  const double none = std::numeric_limits<double>::lowest();
  h.top.assign(nb, none);
  for (std::size_t i = 0; i < cloud.x.size(); ++i) {
    const std::size_t b = std::min(nb - 1, static_cast<std::size_t>((cloud.x[i] - h.x0) / bin));
    h.top[b] = std::max(h.top[b], cloud.y[i] + 0.5 * spacing);
  }
  // Fill empty bins from their neighbours so the surface is continuous.
  for (std::size_t b = 0; b < nb; ++b) {
    if (h.top[b] != none) continue;
    std::size_t l = b, r = b;
    while (l > 0 && h.top[l] == none) --l;
    while (r + 1 < nb && h.top[r] == none) ++r;
    const bool hl = h.top[l] != none, hr = h.top[r] != none;
    h.top[b] = hl && hr ? h.top[l] + (h.top[r] - h.top[l]) * double(b - l) / double(r - l)
                        : (hl ? h.top[l] : (hr ? h.top[r] : 0.0));
  }
  return h;
}

double estimateSpacing(const ParticleCloud& cloud) {
  double mean = 0.0;
  for (double v : cloud.volume) mean += v;
  mean /= static_cast<double>(std::max<std::size_t>(1, cloud.volume.size()));
  return cloud.planar ? std::sqrt(mean) : std::cbrt(mean);
}

}  // namespace landslide::coupling
