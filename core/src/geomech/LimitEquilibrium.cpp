#include "landslide/geomech/LimitEquilibrium.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace landslide {

std::optional<double> bishopFactorOfSafety(const SlopeGeometry& g, const SlipCircle& c, const SoilStrength& s,
                                           const BishopOptions& o) {
  const double x0 = std::max(g.xMin(), c.xc - c.radius), x1 = std::min(g.xMax(), c.xc + c.radius);
  if (!(x1 > x0)) return std::nullopt;
  auto slip = [&](double x) {
    const double dx = x - c.xc;
    const double yc = c.yc - std::sqrt(std::max(0.0, c.radius * c.radius - dx * dx));
    return std::max(yc, g.base);
  };
  // The sliding mass: where the slip surface lies below the ground. It must not reach the roller ends.
  const int n = o.slices;
  const double probe = (x1 - x0) / (20.0 * n);
  double left = x0, right = x1;
  {
    const int fine = 20 * n;
    int first = -1, last = -1;
    for (int i = 0; i <= fine; ++i) {
      const double x = x0 + (x1 - x0) * i / fine;
      if (g.surfaceHeight(x) - slip(x) > 1e-9) {
        if (first < 0) first = i;
        last = i;
      }
    }
    if (first < 0) return std::nullopt;
    left = x0 + (x1 - x0) * std::max(0, first - 1) / fine;
    right = x0 + (x1 - x0) * std::min(fine, last + 1) / fine;
    if ((first == 0 && c.xc - c.radius < g.xMin()) || (last == fine && c.xc + c.radius > g.xMax()))
      return std::nullopt;  // the circle leaves through an end wall
  }
  (void)probe;
  const double b = (right - left) / n;
  std::vector<double> W(n), sina(n), cosa(n);
  double drive = 0.0;
  for (int i = 0; i < n; ++i) {
    const double xm = left + (i + 0.5) * b;
    const double h = std::max(0.0, g.surfaceHeight(xm) - slip(xm));
    W[i] = s.unit_weight * b * h;
    // Base inclination from the slip surface itself (zero where it follows the base).
    const double dy = slip(xm + 0.5 * b) - slip(xm - 0.5 * b);
    const double len = std::hypot(b, dy);
    sina[i] = -dy / len;  // positive where the base descends to the right
    cosa[i] = b / len;
    drive += W[i] * sina[i];
  }
  // The mass slides towards the side its weight drives it; mirror the angle for left-facing slopes.
  if (drive < 0.0) {
    for (double& v : sina) v = -v;
    drive = -drive;
  }
  if (!(drive > 1e-9 * s.unit_weight)) return std::nullopt;
  const double tphi = std::tan(s.friction_angle * M_PI / 180.0);
  double F = 1.0;
  for (int it = 0; it < o.max_iterations; ++it) {
    double resist = 0.0;
    for (int i = 0; i < n; ++i) {
      if (W[i] <= 0.0) continue;
      const double m = cosa[i] + sina[i] * tphi / F;
      if (m < 0.2) return std::nullopt;  // Bishop's m_alpha breaks down (steep exits): reject the circle
      resist += (s.cohesion * b + W[i] * tphi) / m;
    }
    const double next = resist / drive;
    if (std::abs(next - F) < o.tolerance * F) return next;
    F = next;
  }
  return F;
}

CriticalCircle findCriticalCircle(const SlopeGeometry& g, const SoilStrength& s, const BishopOptions& o) {
  double ymax = g.base, ymin = std::numeric_limits<double>::max();
  for (const auto& p : g.surface) ymax = std::max(ymax, p.second), ymin = std::min(ymin, p.second);
  const double H = std::max(ymax - g.base, 1e-6);
  const double L = g.xMax() - g.xMin();
  CriticalCircle best;
  best.factor_of_safety = std::numeric_limits<double>::infinity();
  auto consider = [&](const SlipCircle& c) {
    const auto F = bishopFactorOfSafety(g, c, s, o);
    if (F && *F > 0.0 && *F < best.factor_of_safety) best = {c, *F};
    return F;
  };
  const int nx = 40, ny = 25, nr = 30;
  for (int i = 0; i <= nx; ++i) {
    const double xc = g.xMin() + L * i / nx;
    for (int j = 1; j <= ny; ++j) {
      const double yc = ymin + 3.0 * H * j / ny;
      const double rmin = std::max(1e-3, yc - ymax), rmax = yc - g.base + H;
      for (int k = 1; k <= nr; ++k) consider({xc, yc, rmin + (rmax - rmin) * k / nr});
    }
  }
  // Pattern search from the best grid circle.
  double step = std::max(L / nx, H / ny);
  while (step > 1e-3 * H && std::isfinite(best.factor_of_safety)) {
    bool improved = false;
    const SlipCircle c0 = best.circle;
    const double d[6][3] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
    for (const auto& e : d) {
      const double before = best.factor_of_safety;
      consider({c0.xc + step * e[0], c0.yc + step * e[1], c0.radius + step * e[2]});
      improved |= best.factor_of_safety < before;
    }
    if (!improved) step *= 0.5;
  }
  return best;
}

double criticalCohesionLem(const SlopeGeometry& g, SoilStrength s, double tolerance) {
  BishopOptions o;
  auto fos = [&](double c) {
    s.cohesion = c;
    return findCriticalCircle(g, s, o).factor_of_safety;
  };
  double lo = 0.0, hi = 1000.0;
  while (fos(hi) < 1.0 && hi < 1e9) hi *= 2.0;
  if (fos(lo) >= 1.0) return 0.0;  // stable without cohesion
  while (hi - lo > tolerance) {
    const double mid = 0.5 * (lo + hi);
    (fos(mid) < 1.0 ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

}  // namespace landslide
