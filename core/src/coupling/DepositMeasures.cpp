#include "landslide/coupling/DepositMeasures.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "landslide/dem/ContactGeometry.hpp"

namespace landslide::coupling {

double topOf(const dem::DemParticles& p, std::size_t i) {
  const dem::BodyPose pose{&p.shape[i], p.position[i], p.orientation[i].toRotationMatrix()};
  return p.position[i].y() + dem::supportWorld(pose, Vec3::UnitY()).y();
}
double highestTop(const dem::DemParticles& p) {
  double h = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) h = std::max(h, topOf(p, i));
  return h;
}
double frontOf(const dem::DemParticles& p, std::size_t i) {
  const dem::BodyPose pose{&p.shape[i], p.position[i], p.orientation[i].toRotationMatrix()};
  return p.position[i].x() + dem::supportWorld(pose, Vec3::UnitX()).x();
}

double frontMaterialSpeed(const std::vector<Vec3>& position, const std::vector<Vec3>& velocity,
                          const std::vector<double>& mass, std::size_t count, std::size_t leading) {
  std::vector<std::size_t> order(count);
  std::iota(order.begin(), order.end(), 0);
  const std::size_t k = std::min(count, std::max<std::size_t>(1, leading));
  std::partial_sort(order.begin(), order.begin() + k, order.end(),
                    [&](std::size_t a, std::size_t b) { return position[a].x() > position[b].x(); });
  double m = 0.0, mv = 0.0;
  for (std::size_t j = 0; j < k; ++j) m += mass[order[j]], mv += mass[order[j]] * velocity[order[j]].norm();
  return m > 0 ? mv / m : 0.0;
}

double frontThickness(double size, double min_thickness) { return std::max(0.25 * size, min_thickness); }

DepositFront depositFront(const dem::DemParticles& p, double size, double slice, double min_thickness) {
  std::vector<FrontBody> bodies(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double front = frontOf(p, i);
    bodies[i] = {2.0 * p.position[i].x() - front, front, p.shape[i].volume()};
  }
  return depositFront(std::move(bodies), size, slice, min_thickness);
}

DepositFront depositFront(std::vector<FrontBody> bodies, double size, double slice, double min_thickness) {
  // By centre, so that the order (and the result) is the one the bodies' positions give.
  const auto centre = [](const FrontBody& b) { return 0.5 * (b.back + b.front); };
  std::sort(bodies.begin(), bodies.end(), [&](const auto& a, const auto& b) { return centre(a) < centre(b); });
  DepositFront f;
  f.thickness = frontThickness(size, min_thickness);
  if (bodies.empty()) return f;
  // From the median body forward: bodies left behind upslope do not cut the mass short.
  const std::size_t n = bodies.size(), median = n / 2;
  // Bins two sizes wide, so that a lattice (an SPH column at the start) never leaves one empty.
  const double bin_width = 2.0 * size;
  const double x0 = centre(bodies[median]);
  const double least = f.thickness * bin_width * slice;  // volume a bin at least
  std::size_t k = median, kept = median;
  double front = bodies[median].front;
  for (long bin = 0; k < n; ++bin) {
    double volume = 0.0, bin_front = front;
    std::size_t next = k;
    for (; next < n && centre(bodies[next]) < x0 + (bin + 1) * bin_width; ++next)
      volume += bodies[next].volume, bin_front = std::max(bin_front, bodies[next].front);
    if (volume < least) break;
    front = bin_front;
    kept = k = next;
  }
  f.x = front;
  f.detached = n - kept;
  return f;
}

DepositMeasures measureDeposit(const dem::DemParticles& p, const RunoutGround& ground, const Point2& crown,
                               double slice, double bin, double min_thickness) {
  std::vector<DepositBody> bodies(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double front = frontOf(p, i);
    bodies[i] = {p.position[i].x(), 2.0 * p.position[i].x() - front, front, topOf(p, i), p.mass[i], p.shape[i].volume()};
  }
  return measureDeposit(bodies, ground, crown, slice, bin, min_thickness);
}

DepositMeasures measureDeposit(const std::vector<DepositBody>& bodies, const RunoutGround& ground,
                               const Point2& crown, double slice, double bin, double min_thickness) {
  DepositMeasures m;
  std::vector<FrontBody> front_bodies(bodies.size());
  for (std::size_t i = 0; i < bodies.size(); ++i) front_bodies[i] = {bodies[i].back, bodies[i].front, bodies[i].volume};
  const DepositFront f = depositFront(std::move(front_bodies), 0.5 * bin, slice, min_thickness);
  m.front_x = f.x;
  m.detached = f.detached;
  m.front_thickness = f.thickness;
  m.runout_distance = f.x - ground.lower_exit_x;
  const double tip_y = ground.heightAt(f.x);
  m.travel_angle_deg = std::atan2(crown.y - tip_y, f.x - crown.x) * 180.0 / M_PI;
  double total = 0.0, on_plane = 0.0;
  for (const DepositBody& b : bodies) {
    total += b.mass;
    if (b.x < ground.lower_exit_x) on_plane += b.mass;
  }
  m.fraction_on_slip_plane = total > 0 ? on_plane / total : 0.0;
  if (bodies.empty()) return m;
  // Thickness profile: the highest top in each bin above the run-out ground there.
  double xlo = 1e300, xhi = -1e300;
  for (const DepositBody& b : bodies) xlo = std::min(xlo, b.x), xhi = std::max(xhi, b.x);
  m.profile.bin = bin;
  m.profile.x0 = std::floor(xlo / bin) * bin;
  const std::size_t nb = static_cast<std::size_t>(std::ceil((xhi - m.profile.x0) / bin)) + 1;
  m.profile.thickness.assign(nb, 0.0);
  for (const DepositBody& body : bodies) {
    const std::size_t b = std::min(nb - 1, static_cast<std::size_t>((body.x - m.profile.x0) / bin));
    const double xc = m.profile.x0 + (b + 0.5) * bin;
    m.profile.thickness[b] = std::max(m.profile.thickness[b], body.top - ground.heightAt(xc));
  }
  for (double t : m.profile.thickness) {
    m.max_thickness = std::max(m.max_thickness, t);
    m.volume += std::max(0.0, t) * bin * slice;
  }
  return m;
}

}  // namespace landslide::coupling
