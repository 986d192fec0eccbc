// The reference slope of Zienkiewicz et al. (1975) in plane strain at 0.5 m spacing: the paper finds it
// stable for c >= 4 kPa and failed for c <= 3 kPa (Figure 2). One gravity stage is shared by all cases.
#include <gtest/gtest.h>

#include <cstdio>

#include "SolverFixtures.hpp"

using namespace landslide;

namespace {

SolverSettings referenceSlope(double cohesion) {
  SolverSettings s;
  s.domain.dimension = 2;
  s.geometry.surface = {{0, 10}, {15, 10}, {35, 0}, {50, 0}};
  s.discretisation.spacing = 0.5;
  s.material.cohesion = cohesion;
  s.material.dilatancy_angle = s.material.friction_angle;  // beta = alpha, as in the paper
  s.time.end = 8.0;
  s.time.output_interval = 1e9;
  s.failure.slope_height = 10.0;
  return s;
}

const SolverState& gravityStage() {
  static const SolverState state = [] {
    SolverSettings s = referenceSlope(3000.0);
    s.loading.mode = LoadingMode::Gravity;
    SphSolver solver(s);
    landslide::testing::NullObserver obs;
    solver.run(obs);
    EXPECT_TRUE(solver.equilibriumTime().has_value());
    return solver.state();
  }();
  return state;
}

FailureDecision decide(double cohesion) {
  SphSolver solver(referenceSlope(cohesion));
  solver.restore(gravityStage());
  landslide::testing::NullObserver obs;
  solver.run(obs);
  const FailureDecision d = solver.failureDetector().decision();
  std::printf("c = %.0f Pa: %s at t = %.2f s, normalised displacement %.5f (%s)\n", cohesion,
              d.failed ? "failed" : "stable", d.time, d.normalised_displacement, d.reason.c_str());
  return d;
}

TEST(SlopeStability, StableAt30kPa) {
  const FailureDecision d = decide(30e3);
  EXPECT_TRUE(d.decided);
  EXPECT_FALSE(d.failed);
  EXPECT_EQ(d.reason, "critical_point");
}

TEST(SlopeStability, StableAt10kPa) {
  const FailureDecision d = decide(10e3);
  EXPECT_FALSE(d.failed);
  EXPECT_EQ(d.reason, "critical_point");
}

TEST(SlopeStability, FailedAt1kPa) {
  const FailureDecision d = decide(1e3);
  EXPECT_TRUE(d.failed);
  EXPECT_GT(d.normalised_displacement, 0.001);
}

TEST(SlopeStability, PlasticStrainLocalisesOnlyWhenFailing) {
  // Figure 3 of the paper: at 30 kPa the plastic strain stays below 0.4%; at 1 kPa a shear band forms.
  auto maxPlastic = [](double c) {
    SolverSettings s = referenceSlope(c);
    s.stop_on_decision = false;
    s.time.end = gravityStage().time + 1.5;
    SphSolver solver(s);
    solver.restore(gravityStage());
    landslide::testing::NullObserver obs;
    solver.run(obs);
    const ParticleSet& p = solver.particles();
    double peak = 0.0;
    std::size_t above = 0;
    for (std::size_t a = 0; a < p.soilCount(); ++a) {
      peak = std::max(peak, p.von_mises_plastic_strain[a]);
      above += p.von_mises_plastic_strain[a] > 0.01;
    }
    std::printf("c = %.0f Pa: max von Mises plastic strain %.4f, %zu particles above 1%%\n", c, peak, above);
    return std::pair{peak, above};
  };
  const auto [stable_peak, stable_count] = maxPlastic(30e3);
  const auto [failed_peak, failed_count] = maxPlastic(1e3);
  EXPECT_LT(stable_peak, 0.004);
  EXPECT_GT(failed_peak, 0.05);
  EXPECT_GT(failed_count, 20u);  // a band, not a few particles
}

}  // namespace
