// Geostatic column: flat ground 10 m deep between rollers on a fixed base, elastic, loaded by damped
// gravity to equilibrium. Reference: sigma_v = rho g depth and, in uniaxial strain,
// sigma_h = nu / (1 - nu) sigma_v (K0 of linear elasticity).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

#include "SolverFixtures.hpp"

using namespace landslide;
using landslide::testing::flatColumn;

namespace {

constexpr double kDepth = 10.0;
constexpr double kWidth = 6.0;
constexpr double kSpacing = 0.5;

struct Profile {
  std::map<int, double> sv, sh, shz;  // per lattice row (0 = top): mean sigma_yy, sigma_xx, sigma_zz
};

Profile equilibriumProfile(int dimension) {
  SphSolver solver(flatColumn(dimension, kDepth, kWidth, kSpacing));
  landslide::testing::NullObserver obs;
  solver.run(obs);
  EXPECT_TRUE(solver.equilibriumTime().has_value()) << "no equilibrium within the gravity stage";
  const ParticleSet& p = solver.particles();
  std::map<int, int> count;
  Profile prof;
  for (std::size_t a = 0; a < p.soilCount(); ++a) {
    const Vec3& x0 = p.initial_position[a];
    // Away from the rollers, where the lateral state is uniform.
    if (x0.x() < 1.5 || x0.x() > kWidth - 1.5) continue;
    const int row = static_cast<int>(std::lround((kDepth - x0.y()) / kSpacing - 0.5));
    prof.sv[row] += p.stress[a](1, 1);
    prof.sh[row] += p.stress[a](0, 0);
    prof.shz[row] += p.stress[a](2, 2);
    ++count[row];
  }
  for (auto& [row, n] : count) {
    prof.sv[row] /= n;
    prof.sh[row] /= n;
    prof.shz[row] /= n;
  }
  return prof;
}

void expectGeostatic(const Profile& prof) {
  const MaterialParameters m;
  const double g = 9.81;
  const double k0 = m.poisson_ratio / (1.0 - m.poisson_ratio);
  double worst_v = 0.0, worst_h = 0.0;
  for (const auto& [row, sv] : prof.sv) {
    if (row < 2) continue;  // the top two layers are excluded
    const double depth = (row + 0.5) * kSpacing;
    const double expected = -m.density * g * depth;
    worst_v = std::max(worst_v, std::abs(sv / expected - 1.0));
    worst_h = std::max(worst_h, std::abs(prof.sh.at(row) / (k0 * sv) - 1.0));
    EXPECT_NEAR(sv / expected, 1.0, 0.03) << "row " << row << " depth " << depth;
    EXPECT_NEAR(prof.sh.at(row) / (k0 * sv), 1.0, 0.05) << "row " << row << " sigma_xx";
    // Plane strain keeps sigma_zz: nu / (1 - nu) sigma_v as well in uniaxial strain.
    EXPECT_NEAR(prof.shz.at(row) / (k0 * sv), 1.0, 0.05) << "row " << row << " sigma_zz";
  }
  std::printf("geostatic: worst sigma_v error %.2f%%, worst sigma_h/K0 error %.2f%%\n", 100 * worst_v, 100 * worst_h);
}

TEST(Geostatic, PlaneStrainColumnMatchesRhoGDepthAndK0) { expectGeostatic(equilibriumProfile(2)); }

TEST(Geostatic, PeriodicSliceAgreesWithPlaneStrainWithin2Percent) {
  const Profile p2 = equilibriumProfile(2);
  const Profile p3 = equilibriumProfile(3);
  expectGeostatic(p3);
  double worst = 0.0;
  for (const auto& [row, sv] : p2.sv) {
    if (row < 2) continue;
    worst = std::max({worst, std::abs(p3.sv.at(row) / sv - 1.0), std::abs(p3.sh.at(row) / p2.sh.at(row) - 1.0)});
    EXPECT_NEAR(p3.sv.at(row) / sv, 1.0, 0.02) << "row " << row << " sigma_yy";
    EXPECT_NEAR(p3.sh.at(row) / p2.sh.at(row), 1.0, 0.02) << "row " << row << " sigma_xx";
  }
  std::printf("geostatic: worst 3D/2D stress difference %.3f%%\n", 100 * worst);
}

}  // namespace
