// The SPH column collapse (the aluminium-rod column of Bui et al. 2008, a = 0.5) against theory:
// - the failure plane of the released column: Rankine's 45 + phi/2 for a Coulomb (associated, psi = phi)
//   material, and Roscoe's 45 + psi/2 for a non-dilatant one (psi = 0): the orientation of a shear band
//   is set by the flow rule (Vardoulakis 1980), the angle is measured, not put in;
// - the tank's walls keep a fast, stress-free sheet of soil in (a frictionless base lets it slide into
//   the end wall and, before the walls held, through the corner);
// - the geostatic start: an elastic layer between roller walls, given sigma_xx = nu/(1 - nu) sigma_yy,
//   is in equilibrium at t = 0 (the stress-free start is not: it falls under its own weight).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "SolverFixtures.hpp"
#include "landslide/coupling/FailureLine.hpp"
#include "landslide/sph/SphSolver.hpp"

using namespace landslide;
using landslide::testing::NullObserver;

namespace {
constexpr double kPhi = 19.8;  // deg, the rods' friction angle
constexpr double kH0 = 0.1, kL0 = 0.2, kTank = 0.5;

SolverSettings column(double dilatancy_deg, double spacing) {
  SolverSettings s;
  s.domain.dimension = 2;
  s.geometry.surface = {{0.0, kH0}, {kL0, kH0}, {kL0, 0.0}, {kTank, 0.0}};
  s.geometry.base = 0.0;
  s.discretisation.spacing = spacing;
  s.discretisation.end_walls = ParticleKind::RollerWall;
  s.discretisation.base_wall = ParticleKind::FixedWall;
  s.discretisation.wall_height = 0.15;
  s.material.density = 2080;
  s.material.youngs_modulus = 0.84e6;
  s.material.poisson_ratio = 0.3;
  s.material.cohesion = 0.0;
  s.material.friction_angle = kPhi;
  s.material.dilatancy_angle = dilatancy_deg;
  s.loading.mode = LoadingMode::Dynamic;
  s.loading.geostatic_initial_stress = true;
  s.loading.k0 = 1.0 - std::sin(kPhi * M_PI / 180.0);
  s.time.output_interval = 1e9;
  s.failure.slope_height = kH0;
  return s;
}

double failureAngleAt(double dilatancy_deg, double time) {
  SolverSettings s = column(dilatancy_deg, 0.005);
  s.time.end = time;
  SphSolver solver(s);
  NullObserver obs;
  solver.run(obs);
  const ParticleSet& p = solver.particles();
  const std::vector<Vec3> x(p.position.begin(), p.position.begin() + p.soilCount());
  const std::vector<double> ep(p.plastic_strain.begin(), p.plastic_strain.begin() + p.soilCount());
  const coupling::FailureLine line = coupling::measureFailureLine(x, ep, 0.005, 0.0, kH0, 0.05);
  EXPECT_TRUE(line.found);
  EXPECT_GE(line.rows, 10);
  // The boundary is straight (scatter under a spacing).
  std::printf("psi %.1f: angle %.2f deg, toe %.4f m, rms %.4f m, rows %d\n", dilatancy_deg, line.angle_deg, line.toe_x, line.rms, line.rows);
  EXPECT_LT(line.rms, 0.005);
  return line.angle_deg;
}
}  // namespace

TEST(ColumnCollapse, FailurePlaneAtRankineAngleForCoulombAndRoscoeAngleForNonDilatantSoil) {
  const double rankine = 45.0 + kPhi / 2.0, roscoe = 45.0;
  // The failure plane is fully formed through the column's height by 0.08 s; both are read at 0.1 s,
  // while the wedge has moved less than a fifth of the column's length.
  const double associated = failureAngleAt(kPhi, 0.1);
  const double non_dilatant = failureAngleAt(0.0, 0.1);
  EXPECT_NEAR(associated, rankine, 5.0);
  EXPECT_NEAR(non_dilatant, roscoe, 5.0);
  EXPECT_GT(associated - non_dilatant, 5.0);
}

TEST(ColumnCollapse, TankWallsKeepAFastSheetInOnAFrictionlessBase) {
  SolverSettings s = column(0.0, 0.005);
  s.discretisation.base_wall = ParticleKind::RollerWall;
  s.time.end = 0.6;  // the front reaches the end wall at about 0.35 s and piles up there
  SphSolver solver(s);
  NullObserver obs;
  solver.run(obs);
  const ParticleSet& p = solver.particles();
  double front = 0.0;
  for (std::size_t a = 0; a < p.soilCount(); ++a) {
    const Vec3& x = p.position[a];
    ASSERT_GE(x.y(), 0.0) << "particle " << p.id[a] << " below the base";
    ASSERT_GE(x.x(), 0.0) << "particle " << p.id[a] << " behind the back wall";
    ASSERT_LE(x.x(), kTank) << "particle " << p.id[a] << " through the end wall";
    front = std::max(front, x.x());
  }
  EXPECT_GT(front, kTank - 0.01);  // it did reach the end wall
}

TEST(ColumnCollapse, GeostaticStartOfAnElasticLayerIsAtRest) {
  auto layer = [](bool geostatic) {
    SolverSettings s = column(0.0, 0.005);
    s.geometry.surface = {{0.0, kH0}, {kL0, kH0}};
    s.constitutive_model = "linear_elastic";
    s.loading.geostatic_initial_stress = geostatic;
    s.loading.k0 = s.material.poisson_ratio / (1.0 - s.material.poisson_ratio);  // confined elastic layer
    s.time.end = 0.02;
    SphSolver solver(s);
    NullObserver obs;
    solver.run(obs);
    return solver.measure().max_speed;
  };
  const double at_rest = layer(true), from_stress_free = layer(false);
  // Stress-free, the layer falls by its own weight until the P wave (2 H / c_p = 8 ms) stops it:
  // speeds of order g * 4 ms = 4 cm/s. Geostatic, what moves is the lattice's discretisation error.
  EXPECT_GT(from_stress_free, 0.01);
  EXPECT_LT(at_rest, 0.05 * from_stress_free);
}
