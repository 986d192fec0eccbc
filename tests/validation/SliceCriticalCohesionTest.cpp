// The critical cohesion of the reference slope at 0.5 m spacing, against the paper (Figure 4: stable at
// 4 kPa, failed at 3 kPa) in plane strain and in the 3D periodic slice, and the decisions next to it.
// The plane-strain critical cohesion c2 is bracketed by bisection; the slope must then stand at 1.15 c2
// and fail at 0.85 c2 (decisions near the threshold, not only far from it), and the 3D slice must fail
// at 0.9 c2 and stand at 1.1 c2, which puts its own critical cohesion within 10% of c2. Every trial is
// decided by the critical-point rule (none by time.end, none by a breakdown).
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
  EXPECT_EQ(d.reason, "critical_point") << dimension << "D c = " << cohesion << " Pa was not decided at a critical point";
  return d.failed;
}

TEST(SliceCriticalCohesion, PaperBracketInPlaneStrainAndTheSliceAndDecisionsNextToTheThreshold) {
  const SolverState g2 = gravity(2);
  double lo = 2500.0, hi = 5000.0;
  ASSERT_TRUE(fails(2, g2, lo));
  ASSERT_FALSE(fails(2, g2, hi));
  while (hi - lo > 100.0) {
    const double mid = 0.5 * (lo + hi);
    (fails(2, g2, mid) ? lo : hi) = mid;
  }
  const double c2 = 0.5 * (lo + hi);
  std::printf("plane strain critical cohesion %.0f Pa (failed %.0f, stable %.0f)\n", c2, lo, hi);
  EXPECT_GE(lo, 3000.0) << "plane strain fails above 3 kPa: below the paper's bracket";
  EXPECT_LE(hi, 4000.0) << "plane strain stands only above 4 kPa: above the paper's bracket";

  // Next to the threshold: 15% either side is decided the right way.
  EXPECT_FALSE(fails(2, g2, 1.15 * c2)) << "plane strain fails at 1.15 times its critical cohesion";
  EXPECT_TRUE(fails(2, g2, 0.85 * c2)) << "plane strain stands at 0.85 times its critical cohesion";

  const SolverState g3 = gravity(3);
  EXPECT_TRUE(fails(3, g3, 0.9 * c2)) << "3D slice stands 10% below the plane-strain critical cohesion";
  EXPECT_FALSE(fails(3, g3, 1.1 * c2)) << "3D slice fails 10% above the plane-strain critical cohesion";
  // The slice's bracket [0.9 c2, 1.1 c2] must itself lie inside the paper's 3-4 kPa.
  EXPECT_GE(0.9 * c2, 3000.0);
  EXPECT_LE(1.1 * c2, 4000.0);
}

}  // namespace
