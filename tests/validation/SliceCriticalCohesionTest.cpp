// The 3D periodic slice and plane strain agree on the critical cohesion of the reference slope within 10%:
// the plane-strain critical cohesion c2 is bracketed by bisection, then the 3D slice must fail at 0.9 c2
// and stand at 1.1 c2, which puts its own critical cohesion within 10% of c2.
#include <gtest/gtest.h>

#include <cstdio>

#include "SolverFixtures.hpp"

using namespace landslide;

namespace {

SolverSettings slope(int dimension, double cohesion) {
  SolverSettings s;
  s.domain.dimension = dimension;
  s.geometry.surface = {{0, 10}, {15, 10}, {35, 0}, {50, 0}};
  s.geometry.width = 3.0;
  s.discretisation.spacing = 0.5;
  s.material.cohesion = cohesion;
  s.time.end = 8.0;
  s.time.output_interval = 1e9;
  s.failure.slope_height = 10.0;
  return s;
}

SolverState gravity(int dimension) {
  SolverSettings s = slope(dimension, 3000.0);
  s.loading.mode = LoadingMode::Gravity;
  SphSolver solver(s);
  landslide::testing::NullObserver obs;
  solver.run(obs);
  return solver.state();
}

bool fails(int dimension, const SolverState& g, double cohesion) {
  SphSolver solver(slope(dimension, cohesion));
  solver.restore(g);
  landslide::testing::NullObserver obs;
  solver.run(obs);
  const FailureDecision& d = solver.failureDetector().decision();
  std::printf("%dD c = %.0f Pa: %s (normalised displacement %.5f at t = %.2f s, %s)\n", dimension, cohesion,
              d.failed ? "failed" : "stable", d.normalised_displacement, d.time, d.reason.c_str());
  return d.failed;
}

TEST(SliceCriticalCohesion, PeriodicSliceAgreesWithPlaneStrainWithin10Percent) {
  const SolverState g2 = gravity(2);
  double lo = 2500.0, hi = 5000.0;  // the paper's bracket is 3-4 kPa
  ASSERT_TRUE(fails(2, g2, lo));
  ASSERT_FALSE(fails(2, g2, hi));
  while (hi - lo > 100.0) {
    const double mid = 0.5 * (lo + hi);
    (fails(2, g2, mid) ? lo : hi) = mid;
  }
  const double c2 = 0.5 * (lo + hi);
  std::printf("plane strain critical cohesion %.0f Pa (failed %.0f, stable %.0f)\n", c2, lo, hi);

  const SolverState g3 = gravity(3);
  EXPECT_TRUE(fails(3, g3, 0.9 * c2)) << "3D slice stands 10% below the plane-strain critical cohesion";
  EXPECT_FALSE(fails(3, g3, 1.1 * c2)) << "3D slice fails 10% above the plane-strain critical cohesion";
}

}  // namespace
