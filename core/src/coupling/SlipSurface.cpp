#include "landslide/coupling/SlipSurface.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <map>
#include <unordered_map>

namespace landslide::coupling {

namespace {

// A reference curve fitted to the band: a circle, or a line where the band is flatter than any circle.
struct Curve {
  bool circle = true;
  double cx = 0, cy = 0, r = 0;           // circle
  double px = 0, py = 0, dx = 1, dy = 0;  // line through p with unit direction d
  double mean_angle = 0;                  // the band's central angle about the circle centre
  // Arc parameter and signed normal offset of a point.
  void project(double x, double y, double& s, double& n) const {
    if (circle) {
      double a = std::atan2(y - cy, x - cx) - mean_angle;
      while (a > M_PI) a -= 2 * M_PI;
      while (a < -M_PI) a += 2 * M_PI;
      s = a * r;
      n = std::hypot(x - cx, y - cy) - r;
    } else {
      s = (x - px) * dx + (y - py) * dy;
      n = -(x - px) * dy + (y - py) * dx;
    }
  }
  Point2 at(double s, double n) const {
    if (circle) {
      const double a = mean_angle + s / r;
      return {cx + (r + n) * std::cos(a), cy + (r + n) * std::sin(a)};
    }
    return {px + s * dx - n * dy, py + s * dy + n * dx};
  }
};

Eigen::Vector3d solve3(const Eigen::Matrix3d& A, const Eigen::Vector3d& b) {
  return A.colPivHouseholderQr().solve(b);
}

double weightedCircleFit(const std::vector<Point2>& p, const std::vector<double>& w, Curve& c) {
  // Algebraic (Kasa) fit for a start, then Gauss-Newton on the geometric distance.
  Eigen::Matrix3d A = Eigen::Matrix3d::Zero();
  Eigen::Vector3d b = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Eigen::Vector3d row(p[i].x, p[i].y, 1.0);
    A += w[i] * row * row.transpose();
    b += w[i] * row * -(p[i].x * p[i].x + p[i].y * p[i].y);
  }
  const Eigen::Vector3d sol = solve3(A, b);
  c.circle = true;
  c.cx = -0.5 * sol[0];
  c.cy = -0.5 * sol[1];
  c.r = std::sqrt(std::max(0.0, c.cx * c.cx + c.cy * c.cy - sol[2]));
  for (int it = 0; it < 20 && std::isfinite(c.r); ++it) {
    Eigen::Matrix3d N = Eigen::Matrix3d::Zero();
    Eigen::Vector3d g = Eigen::Vector3d::Zero();
    for (std::size_t i = 0; i < p.size(); ++i) {
      const double d = std::max(1e-12, std::hypot(p[i].x - c.cx, p[i].y - c.cy));
      const double res = d - c.r;
      const Eigen::Vector3d J(-(p[i].x - c.cx) / d, -(p[i].y - c.cy) / d, -1.0);
      N += w[i] * J * J.transpose();
      g -= w[i] * J * res;
    }
    const Eigen::Vector3d step = solve3(N, g);
    c.cx += step[0];
    c.cy += step[1];
    c.r += step[2];
    if (step.cwiseAbs().sum() < 1e-10 * c.r) break;
  }
  double sw = 0, se = 0, sx = 0, sy = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double e = std::hypot(p[i].x - c.cx, p[i].y - c.cy) - c.r;
    sw += w[i];
    se += w[i] * e * e;
    sx += w[i] * (p[i].x - c.cx);
    sy += w[i] * (p[i].y - c.cy);
  }
  c.mean_angle = std::atan2(sy, sx);
  return std::isfinite(c.r) ? std::sqrt(se / sw) : std::numeric_limits<double>::infinity();
}

double weightedLineFit(const std::vector<Point2>& p, const std::vector<double>& w, Curve& c) {
  double sw = 0, mx = 0, my = 0;
  for (std::size_t i = 0; i < p.size(); ++i) sw += w[i], mx += w[i] * p[i].x, my += w[i] * p[i].y;
  mx /= sw;
  my /= sw;
  double sxx = 0, sxy = 0, syy = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double ux = p[i].x - mx, uy = p[i].y - my;
    sxx += w[i] * ux * ux;
    sxy += w[i] * ux * uy;
    syy += w[i] * uy * uy;
  }
  const double angle = 0.5 * std::atan2(2 * sxy, sxx - syy);  // principal direction
  c.circle = false;
  c.px = mx;
  c.py = my;
  c.dx = std::cos(angle);
  c.dy = std::sin(angle);
  double se = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double e = -(p[i].x - mx) * c.dy + (p[i].y - my) * c.dx;
    se += w[i] * e * e;
  }
  return std::sqrt(se / sw);
}

// The field smoothed over `radius` in the x-y projection (a 3D slice is averaged across its width),
// weights volume (1 - q)^2; a uniform grid of cells of the radius finds the neighbours.
std::vector<double> smoothField(const ParticleCloud& c, const std::vector<double>& field, double radius) {
  const std::size_t n = c.size();
  const double xmin = *std::min_element(c.x.begin(), c.x.end()), ymin = *std::min_element(c.y.begin(), c.y.end());
  auto cellOf = [&](double x, double y) {
    return std::pair<long, long>{static_cast<long>(std::floor((x - xmin) / radius)),
                                 static_cast<long>(std::floor((y - ymin) / radius))};
  };
  std::unordered_map<long long, std::vector<std::size_t>> grid;
  auto key = [](long i, long j) { return (static_cast<long long>(i) << 32) ^ static_cast<long long>(j & 0xffffffff); };
  for (std::size_t i = 0; i < n; ++i) {
    const auto [ci, cj] = cellOf(c.x[i], c.y[i]);
    grid[key(ci, cj)].push_back(i);
  }
  std::vector<double> smooth(n, 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    const auto [ci, cj] = cellOf(c.x[i], c.y[i]);
    double sw = 0, sv = 0;
    for (long a = ci - 1; a <= ci + 1; ++a)
      for (long b = cj - 1; b <= cj + 1; ++b) {
        const auto it = grid.find(key(a, b));
        if (it == grid.end()) continue;
        for (const std::size_t j : it->second) {
          const double q = std::hypot(c.x[j] - c.x[i], c.y[j] - c.y[i]) / radius;
          if (q > 1.0) continue;
          const double wgt = c.volume[j] * (1 - q) * (1 - q);
          sw += wgt;
          sv += wgt * field[j];
        }
      }
    smooth[i] = sw > 0 ? sv / sw : field[i];
  }
  return smooth;
}

}  // namespace

double polylineHeightAt(const std::vector<Point2>& points, double x) {
  if (points.empty()) return 0.0;
  if (x <= points.front().x) return points.front().y;
  for (std::size_t i = 1; i < points.size(); ++i)
    if (x <= points[i].x) {
      const double span = points[i].x - points[i - 1].x;
      const double t = span > 0 ? (x - points[i - 1].x) / span : 0.0;
      return points[i - 1].y + t * (points[i].y - points[i - 1].y);
    }
  return points.back().y;
}

double SlipSurface::heightAt(double x) const { return polylineHeightAt(points, x); }

namespace {
void findMobilised(SlipSurface& out, const ParticleCloud& cloud) {
  out.mobilised.clear();
  out.mobilised_volume = out.mobilised_mass = 0.0;
  for (std::size_t i = 0; i < cloud.size(); ++i)
    if (cloud.x[i] >= out.points.front().x && cloud.x[i] <= out.points.back().x &&
        cloud.y[i] > out.heightAt(cloud.x[i])) {
      out.mobilised.push_back(i);
      out.mobilised_volume += cloud.volume[i];
      if (i < cloud.mass.size()) out.mobilised_mass += cloud.mass[i];
    }
}
}  // namespace

void followBase(SlipSurface& s, const ParticleCloud& cloud, const HeightField& ground, double base, double tol) {
  if (!s.found || s.points.size() < 2) return;
  const double step = 0.25 * ground.bin;
  auto onBase = [&](const Point2& p) { return p.y - base <= tol && ground.at(p.x) - base > tol; };
  bool changed = false;
  if (onBase(s.points.back())) {
    double x = s.points.back().x;
    while (x < ground.xmax() && ground.at(x) - base > tol) x += step;
    s.points.push_back({x, base});
    changed = true;
  }
  if (onBase(s.points.front())) {
    double x = s.points.front().x;
    while (x > ground.xmin() && ground.at(x) - base > tol) x -= step;
    s.points.insert(s.points.begin(), {x, base});
    changed = true;
  }
  if (!changed) return;
  s.length = 0.0;
  for (std::size_t i = 1; i < s.points.size(); ++i)
    s.length += std::hypot(s.points[i].x - s.points[i - 1].x, s.points[i].y - s.points[i - 1].y);
  findMobilised(s, cloud);
}

SlipSurface findSlipSurface(const ParticleCloud& cloud, const std::vector<double>& field,
                            const SlipSurfaceSettings& settings) {
  SlipSurface out;
  const std::size_t n = cloud.size();
  if (n == 0 || field.size() != n) return out;
  const double dx = settings.spacing > 0.0 ? settings.spacing : estimateSpacing(cloud);
  const double radius = settings.smoothing_radius > 0.0 ? settings.smoothing_radius : 1.3 * dx;
  out.spacing = dx;
  const std::vector<double> smooth = smoothField(cloud, field, radius);

  const HeightField ground = groundSurface(cloud, dx, dx);
  double peak = 0.0;
  std::vector<char> candidate(n, 0);
  for (std::size_t i = 0; i < n; ++i) {
    candidate[i] = ground.at(cloud.x[i]) - cloud.y[i] >= settings.surface_exclusion * dx;
    if (candidate[i]) peak = std::max(peak, smooth[i]);
  }
  out.peak_value = peak;
  if (!(peak >= settings.minimum_value)) return out;
  std::vector<Point2> band;
  std::vector<double> w;
  for (std::size_t i = 0; i < n; ++i)
    if (candidate[i] && smooth[i] >= settings.band_fraction * peak) {
      band.push_back({cloud.x[i], cloud.y[i]});
      w.push_back(smooth[i] * cloud.volume[i]);
    }
  if (band.size() < 5) return out;

  Curve circle, line;
  const double e_circle = weightedCircleFit(band, w, circle);
  const double e_line = weightedLineFit(band, w, line);
  double extent = 0;
  for (const Point2& p : band) extent = std::max(extent, std::hypot(p.x - band[0].x, p.y - band[0].y));
  const Curve curve = (e_circle < e_line && circle.r < 50.0 * extent) ? circle : line;

  // Mid-surface: weighted mean normal offset per arc-length bin of one spacing.
  std::map<long, std::pair<double, double>> bins;  // bin -> (sum w n, sum w)
  for (std::size_t i = 0; i < band.size(); ++i) {
    double s, nn;
    curve.project(band[i].x, band[i].y, s, nn);
    auto& acc = bins[std::lround(std::floor(s / dx))];
    acc.first += w[i] * nn;
    acc.second += w[i];
  }
  // Bins cut short by the free surface, the base or the band's ends hold a lopsided part of the band:
  // they are left to the extension along the fitted curve.
  std::vector<double> weights;
  double sum_wn = 0, sum_w = 0;
  for (const auto& [b, acc] : bins) {
    weights.push_back(acc.second);
    sum_wn += acc.first;
    sum_w += acc.second;
  }
  std::nth_element(weights.begin(), weights.begin() + weights.size() / 2, weights.end());
  const double typical = weights[weights.size() / 2];
  const double mean_offset = sum_wn / sum_w;
  // The offset of a bin: the band's weighted mean over the bins within the window, each weighted by a
  // triangle in arc length, so that the lattice's bin-to-bin jumps do not make a staircase.
  const long window = std::lround(std::max(0.0, settings.mid_surface_window));
  std::vector<Point2> mid;
  for (const auto& [b, acc] : bins) {
    if (acc.second < 0.5 * typical) continue;
    double swn = 0.0, sw = 0.0;
    for (long j = b - window; j <= b + window; ++j) {
      const auto it = bins.find(j);
      if (it == bins.end()) continue;
      const double k = double(window + 1 - std::labs(j - b));
      swn += k * it->second.first;
      sw += k * it->second.second;
    }
    mid.push_back(curve.at((b + 0.5) * dx, swn / sw));
  }
  // Clip to the soil: the band's mid-surface must lie below the free surface.
  mid.erase(std::remove_if(mid.begin(), mid.end(), [&](const Point2& p) { return p.y > ground.at(p.x); }), mid.end());
  if (mid.size() < 2) return out;
  // Extend along the fitted curve (at the band's mean offset) to the free surface at both ends; an
  // extension that leaves through the bottom of the soil stops there.
  const double xlo = ground.xmin(), xhi = ground.xmax();
  const double bottom = *std::min_element(cloud.y.begin(), cloud.y.end()) - 0.5 * dx;
  int exits_on_surface = 0;
  auto extend = [&](const Point2& from, double direction) {
    std::vector<Point2> ext;
    double s, nn;
    curve.project(from.x, from.y, s, nn);
    nn = mean_offset;
    Point2 prev = from;
    for (int k = 1; k < 4000; ++k) {
      const Point2 p = curve.at(s + direction * k * 0.25 * dx, nn);
      if (p.x < xlo || p.x > xhi || p.y < bottom) break;
      if (p.y >= ground.at(p.x)) {  // crossed the free surface: interpolate the crossing
        const double f0 = ground.at(prev.x) - prev.y, f1 = ground.at(p.x) - p.y;
        const double t = f0 / std::max(1e-12, f0 - f1);
        const double ex = prev.x + t * (p.x - prev.x);
        ext.push_back({ex, ground.at(ex)});
        ++exits_on_surface;
        break;
      }
      ext.push_back(p);
      prev = p;
    }
    return ext;
  };
  std::vector<Point2> before = extend(mid.front(), -1.0), after = extend(mid.back(), +1.0);
  std::vector<Point2> pts(before.rbegin(), before.rend());
  pts.insert(pts.end(), mid.begin(), mid.end());
  pts.insert(pts.end(), after.begin(), after.end());
  if (pts.front().x > pts.back().x) std::reverse(pts.begin(), pts.end());

  out.found = true;
  out.reaches_free_surface = exits_on_surface == 2;
  out.points = std::move(pts);
  for (std::size_t i = 0; i < out.points.size(); ++i) {
    if (i) out.length += std::hypot(out.points[i].x - out.points[i - 1].x, out.points[i].y - out.points[i - 1].y);
    out.max_depth = std::max(out.max_depth, ground.at(out.points[i].x) - out.points[i].y);
  }
  out.circle = curve.circle;
  if (curve.circle) {
    out.xc = curve.cx;
    out.yc = curve.cy;
    out.radius = curve.r;
  }
  findMobilised(out, cloud);
  return out;
}

}  // namespace landslide::coupling
