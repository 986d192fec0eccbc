// Elastic wave: a column on a fixed base between rollers, suddenly loaded by gravity without damping,
// rings in its fundamental uniaxial-strain mode with period T = 4 H / c_p, c_p = sqrt((K + 4G/3) / rho).
#include <gtest/gtest.h>

#include <cstdio>

#include "SolverFixtures.hpp"

using namespace landslide;

namespace {

double measuredPeriod(int dimension, double& expected) {
  const double H = 10.0;
  const auto ring = landslide::testing::ringElasticColumn(landslide::testing::flatColumn(dimension, H, 2.0, 0.5), H);
  expected = ring.expected;
  EXPECT_GE(ring.crossings, 4u);
  std::printf("elastic wave %dD: %zu periods, T = %.5f s, theory %.5f s\n", dimension, ring.crossings - 1, ring.period,
              expected);
  return ring.period;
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
