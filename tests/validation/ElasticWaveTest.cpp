// Elastic wave: a column on a fixed base between rollers, suddenly loaded by gravity without damping,
// rings in its fundamental uniaxial-strain mode with period T = 4 H / c_p, c_p = sqrt((K + 4G/3) / rho).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "SolverFixtures.hpp"

using namespace landslide;

namespace {

// Times at which the signal crosses its mean upwards, linearly interpolated.
std::vector<double> upwardCrossings(const std::vector<double>& t, const std::vector<double>& u, double mean) {
  std::vector<double> c;
  for (std::size_t i = 1; i < u.size(); ++i)
    if (u[i - 1] < mean && u[i] >= mean) c.push_back(t[i - 1] + (mean - u[i - 1]) / (u[i] - u[i - 1]) * (t[i] - t[i - 1]));
  return c;
}

double measuredPeriod(int dimension, double& expected) {
  const double H = 10.0;
  SolverSettings s = landslide::testing::flatColumn(dimension, H, 2.0, 0.5);
  s.loading.mode = LoadingMode::Dynamic;
  s.sph.viscosity_alpha = 0.05;  // light artificial viscosity: the period must not depend on it
  SphSolver solver(s);
  expected = 4.0 * H / s.material.pWaveSpeed();

  // Vertical displacement of the top layer: dominated by the fundamental mode.
  const ParticleSet& p = solver.particles();
  std::vector<std::size_t> top;
  for (std::size_t a = 0; a < p.soilCount(); ++a)
    if (p.initial_position[a].y() > H - 0.5) top.push_back(a);
  std::vector<double> t, u;
  while (solver.time() < 5.0 * expected) {
    solver.step();
    double sum = 0.0;
    for (std::size_t a : top) sum += p.position[a].y() - p.initial_position[a].y();
    t.push_back(solver.time());
    u.push_back(sum / top.size());
  }
  double mean = 0.0;
  for (double x : u) mean += x;
  mean /= u.size();
  const auto c = upwardCrossings(t, u, mean);
  EXPECT_GE(c.size(), 4u);
  std::printf("elastic wave %dD: %zu periods, T = %.5f s, theory %.5f s\n", dimension, c.size() - 1,
              (c.back() - c.front()) / (c.size() - 1), expected);
  return (c.back() - c.front()) / (c.size() - 1);
}

TEST(ElasticWave, PlaneStrainColumnPeriodWithin5Percent) {
  double expected = 0.0;
  const double T = measuredPeriod(2, expected);
  EXPECT_NEAR(T / expected, 1.0, 0.05) << "measured " << T << " s, theory " << expected << " s";
}

TEST(ElasticWave, PeriodicSliceColumnPeriodWithin5Percent) {
  double expected = 0.0;
  const double T = measuredPeriod(3, expected);
  EXPECT_NEAR(T / expected, 1.0, 0.05) << "measured " << T << " s, theory " << expected << " s";
}

}  // namespace
