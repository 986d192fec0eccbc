// SPH error against spacing on the two elastic references of the validation tests, with wall time:
//   --case geostatic: the flat column (10 m deep, 6 m wide, rollers, fixed base) loaded by damped gravity
//     to equilibrium; sigma_v against rho g depth and sigma_h against K0 sigma_v (K0 = nu / (1 - nu)),
//     below the top metre and away from the rollers (1.5 m), largest and RMS relative error per row;
//   --case wave: the same column 10 m deep and 2 m wide under sudden undamped gravity, the period of the
//     top layer's vertical displacement against T = 4 H / c_p, over five periods.
// The columns are the validation tests' (tests/validation/SolverFixtures.hpp), so the bench and the
// tests measure one configuration. Prints one JSON object; bench/sph_error_vs_time.py runs the spacings.
#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <string>
#include <vector>

#include "SolverFixtures.hpp"

using namespace landslide;

namespace {

struct Result {
  double error_max = NAN, error_rms = NAN;       // geostatic: sigma_v; wave: |T/T0 - 1| in error_max
  double error_h_max = NAN, error_h_rms = NAN;   // geostatic: sigma_h against K0 sigma_v
  double measured = NAN, expected = NAN;         // wave: period (s)
  std::size_t particles = 0, steps = 0;
  double end_time = NAN;                         // geostatic: the gravity stage's equilibrium time (s)
  std::string profile;                           // geostatic: [depth, sigma_v / rho g depth, sigma_h / K0 sigma_v] a row
};

Result geostatic(int dimension, double spacing, double equilibrium_speed) {
  constexpr double kDepth = 10.0, kWidth = 6.0;
  SolverSettings settings = landslide::testing::flatColumn(dimension, kDepth, kWidth, spacing);
  // A periodic slice must be at least twice the kernel's reach across: seven spacings at the coarse ones.
  settings.geometry.width = std::max(settings.geometry.width, 7.0 * spacing);
  if (equilibrium_speed > 0.0) settings.loading.equilibrium_speed = equilibrium_speed;
  SphSolver solver(settings);
  landslide::testing::NullObserver obs;
  solver.run(obs);
  const ParticleSet& p = solver.particles();
  std::map<long, double> sv, sh;
  std::map<long, int> count;
  for (std::size_t a = 0; a < p.soilCount(); ++a) {
    const Vec3& x0 = p.initial_position[a];
    if (x0.x() < 1.5 || x0.x() > kWidth - 1.5) continue;
    const long row = std::lround((kDepth - x0.y()) / spacing - 0.5);
    sv[row] += p.stress[a](1, 1);
    sh[row] += p.stress[a](0, 0);
    ++count[row];
  }
  const MaterialParameters m;
  const double k0 = m.poisson_ratio / (1.0 - m.poisson_ratio);
  Result r;
  r.particles = p.soilCount();
  r.steps = solver.stepCount();
  r.end_time = solver.equilibriumTime().value_or(solver.time());
  double sum_v = 0.0, sum_h = 0.0, max_v = 0.0, max_h = 0.0;
  int rows = 0;
  for (const auto& [row, n] : count) {
    const double depth = (row + 0.5) * spacing;
    if (depth < 1.0) continue;
    const double v = sv[row] / n, h = sh[row] / n;
    const double ev = std::abs(v / (-m.density * 9.81 * depth) - 1.0), eh = std::abs(h / (k0 * v) - 1.0);
    char row_text[96];
    std::snprintf(row_text, sizeof row_text, "%s[%.4g, %.5f, %.5f]", r.profile.empty() ? "" : ", ", depth,
                  v / (-m.density * 9.81 * depth), h / (k0 * v));
    r.profile += row_text;
    max_v = std::max(max_v, ev);
    max_h = std::max(max_h, eh);
    sum_v += ev * ev;
    sum_h += eh * eh;
    ++rows;
  }
  r.error_max = max_v;
  r.error_rms = std::sqrt(sum_v / rows);
  r.error_h_max = max_h;
  r.error_h_rms = std::sqrt(sum_h / rows);
  return r;
}

Result wave(int dimension, double spacing) {
  constexpr double H = 10.0;
  SolverSettings s = landslide::testing::flatColumn(dimension, H, 2.0, spacing);
  s.geometry.width = std::max(s.geometry.width, 7.0 * spacing);
  const auto ring = landslide::testing::ringElasticColumn(s, H);
  Result r;
  r.expected = ring.expected;
  r.particles = ring.particles;
  r.steps = ring.steps;
  if (ring.crossings >= 2) {
    r.measured = ring.period;
    r.error_max = std::abs(r.measured / r.expected - 1.0);
  }
  return r;
}

std::string number(double x) {
  if (!std::isfinite(x)) return "null";
  char b[32];
  std::snprintf(b, sizeof b, "%.6g", x);
  return b;
}

}  // namespace

int main(int argc, char** argv) {
  std::string which = "geostatic";
  int dimension = 2;
  double spacing = 0.5, equilibrium_speed = 0.0;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string k = argv[i];
    if (k == "--case") which = argv[i + 1];
    else if (k == "--dimension") dimension = std::atoi(argv[i + 1]);
    else if (k == "--spacing") spacing = std::atof(argv[i + 1]);
    else if (k == "--equilibrium-speed") equilibrium_speed = std::atof(argv[i + 1]);
    else {
      std::fprintf(stderr, "error: unknown option %s; allowed: --case geostatic|wave --dimension 2|3 --spacing S "
                   "--equilibrium-speed V\n",
                   k.c_str());
      return 2;
    }
  }
  if ((which != "geostatic" && which != "wave") || (dimension != 2 && dimension != 3) || !(spacing > 0.0)) {
    std::fprintf(stderr, "error: --case %s --dimension %d --spacing %g; allowed: geostatic|wave, 2|3, > 0\n",
                 which.c_str(), dimension, spacing);
    return 2;
  }
  const auto t0 = std::chrono::steady_clock::now();
  Result r;
  try {
    r = which == "geostatic" ? geostatic(dimension, spacing, equilibrium_speed) : wave(dimension, spacing);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 1;
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("{\"case\": \"%s\", \"dimension\": %d, \"spacing_m\": %g, \"threads\": %d, \"particles\": %zu, "
              "\"steps\": %zu, \"wall_s\": %.3f, \"error_max\": %s, \"error_rms\": %s, \"error_h_max\": %s, "
              "\"error_h_rms\": %s, \"period_s\": %s, \"period_expected_s\": %s, \"equilibrium_time_s\": %s, "
              "\"profile\": [%s]}\n",
              which.c_str(), dimension, spacing, omp_get_max_threads(), r.particles, r.steps, wall,
              number(r.error_max).c_str(), number(r.error_rms).c_str(), number(r.error_h_max).c_str(),
              number(r.error_h_rms).c_str(), number(r.measured).c_str(), number(r.expected).c_str(),
              number(r.end_time).c_str(), r.profile.c_str());
  return 0;
}
