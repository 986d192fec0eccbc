// Coulomb friction walls against the sliding-body law: a body sliding at v0 over a horizontal floor of
// friction coefficient mu decelerates by mu g and stops after v0^2 / (2 mu g). Two cohesionless sheets
// two particles thick, the front of a granular run-out:
// - one sliding as a whole at v0: its centre of mass must stop at v0^2 / (2 mu g);
// - one stretching (v from 0 at its back to v0 at its front), stress-free at the yield cone's apex as a
//   spreading front is: each particle then slides on its own, and the mean distance is the mean of
//   v^2 / (2 mu g) over the particles.
// The sheet sits away from the end walls: a body leaving a mirror wall is pulled back by it.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "SolverFixtures.hpp"
#include "landslide/sph/SphSolver.hpp"

using namespace landslide;
using landslide::testing::NullObserver;

namespace {
constexpr double kMu = 0.36397023426620234;  // tan 20 deg
constexpr double kG = 9.81, kV0 = 1.0, kDx = 0.005;

struct Slide {
  double distance = 0.0;  // of the centre of mass (m)
  double coulomb = 0.0;   // the mean of v0^2 / (2 mu g) over the particles (m)
  double speed = 0.0;     // largest particle speed at the end (m/s)
};

// The sheet from x = 0.1 to 0.2 m; `stretching`: v0 (x - 0.1) / 0.1, else v0 throughout.
Slide slide(bool stretching, ParticleKind base, double end_time) {
  const double thickness = 2 * kDx;
  SolverSettings s;
  s.domain.dimension = 2;
  s.geometry.surface = {{0.0, 0.0}, {0.1, 0.0}, {0.1, thickness}, {0.2, thickness}, {0.2, 0.0}, {1.0, 0.0}};
  s.geometry.base = 0.0;
  s.discretisation.spacing = kDx;
  s.discretisation.base_wall = base;
  s.discretisation.end_walls = ParticleKind::RollerWall;
  s.discretisation.wall_height = 0.05;
  s.discretisation.wall_friction_angle = std::atan(kMu) * 180.0 / M_PI;
  s.material.density = 2000;
  s.material.youngs_modulus = 1e6;
  s.material.poisson_ratio = 0.3;
  s.material.cohesion = 0.0;
  s.material.friction_angle = 30.0;
  s.material.dilatancy_angle = 0.0;
  s.loading.mode = LoadingMode::Dynamic;
  s.loading.geostatic_initial_stress = true;
  s.loading.k0 = 0.5;
  s.loading.gravity = kG;
  s.time.end = end_time;
  s.time.output_interval = 1e9;
  s.failure.slope_height = thickness;
  SphSolver solver(s);
  ParticleSet& p = solver.particles();
  Slide r;
  for (std::size_t a = 0; a < p.soilCount(); ++a) {
    const double v = stretching ? kV0 * (p.position[a].x() - 0.1) / 0.1 : kV0;
    p.velocity[a] = Vec3(v, 0.0, 0.0);
    r.coulomb += v * v / (2.0 * kMu * kG) / p.soilCount();
  }
  NullObserver obs;
  solver.run(obs);
  double m = 0.0;
  for (std::size_t a = 0; a < p.soilCount(); ++a) {
    m += p.mass[a];
    r.distance += p.mass[a] * (p.position[a].x() - p.initial_position[a].x());
    r.speed = std::max(r.speed, p.velocity[a].norm());
  }
  r.distance /= m;
  return r;
}
}  // namespace

TEST(FrictionWall, SlidingSheetStopsAfterTheCoulombDistance) {
  const double t_stop = kV0 / (kMu * kG);  // 0.28 s
  const Slide friction = slide(false, ParticleKind::FrictionWall, 1.5 * t_stop);
  const Slide roller = slide(false, ParticleKind::RollerWall, 1.5 * t_stop);
  std::printf("sheet: slid %.4f m on the friction wall (Coulomb %.4f m), %.4f m on a roller\n", friction.distance,
              friction.coulomb, roller.distance);
  EXPECT_NEAR(friction.distance, friction.coulomb, 0.05 * friction.coulomb);
  EXPECT_LT(friction.speed, 0.05 * kV0);
  EXPECT_GT(roller.distance, 2.5 * friction.coulomb);  // frictionless: about v0 * 1.5 t_stop
}

TEST(FrictionWall, StretchingStressFreeSheetStopsParticleByParticle) {
  const double t_stop = kV0 / (kMu * kG);
  const Slide friction = slide(true, ParticleKind::FrictionWall, 1.5 * t_stop);
  std::printf("stretching sheet: slid %.4f m, Coulomb %.4f m\n", friction.distance, friction.coulomb);
  // Neighbours still touch while they part, so the particles are not quite independent sliders.
  EXPECT_NEAR(friction.distance, friction.coulomb, 0.1 * friction.coulomb);
  EXPECT_LT(friction.speed, 0.05 * kV0);
}
