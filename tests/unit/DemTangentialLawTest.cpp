// The tangential contact laws against their closed forms: Mindlin's stiffness k_t = 8 G* sqrt(R* delta)
// acting on the tangential displacement (Mindlin 1949, as in LAMMPS granular and LIGGGHTS), sticking
// contacts accumulating it step by step, and the Coulomb limit |F_t| = mu F_n with the spring slipping
// back to it; the linear law's k_t = ratio k_n.
#include <gtest/gtest.h>

#include <cmath>

#include "landslide/dem/HertzLaw.hpp"
#include "landslide/dem/TangentialContactLaw.hpp"

using namespace landslide;
using namespace landslide::dem;

namespace {

PairProperties glassBeads() {
  PairProperties p;
  p.effective_radius = 0.01;        // m
  p.effective_shear_modulus = 4e9;  // Pa
  p.effective_mass = 1e-3;          // kg
  p.friction = 0.5;
  return p;
}

// The normal law's response as the tangential laws read it: its force and stiffness, no contact radius
// given (the Mindlin law then takes sqrt(R* d) itself).
NormalResponse normal(double force, double stiffness = 0.0) { return {force, stiffness, 0.0, -1.0}; }

ContactParameters undamped() {
  ContactParameters c;
  c.restitution = 1.0;  // no dashpot: the force is the spring's alone
  return c;
}

}  // namespace

TEST(MindlinTangentialLaw, StiffnessIsEightGStarSqrtRStarDelta) {
  const auto law = makeTangentialContactLaw("mindlin", undamped());
  const PairProperties p = glassBeads();
  const Vec3 n(0, 0, 1), vt(1e-3, 0, 0);
  const double dt = 1e-6, fn = 1e6;  // a large normal force: no slip
  for (const double overlap : {1e-5, 4e-5}) {
    Vec3 spring = Vec3::Zero();
    const Vec3 f = law->force(vt, n, normal(fn), overlap, p, dt, spring);
    const double kt = 8.0 * 4e9 * std::sqrt(0.01 * overlap);  // 1.01e7 N/m at 10 um
    EXPECT_NEAR(f.x(), -kt * 1e-9, 1e-12 * kt * 1e-9) << overlap;
    EXPECT_NEAR(f.y(), 0.0, 1e-20);
    EXPECT_NEAR(spring.x(), 1e-9, 1e-24);
    // A sticking contact accumulates its displacement: a second step doubles the force.
    const Vec3 f2 = law->force(vt, n, normal(fn), overlap, p, dt, spring);
    EXPECT_NEAR(f2.x(), 2.0 * f.x(), 1e-12 * std::abs(f.x()));
  }
}

TEST(MindlinTangentialLaw, SlipsAtTheCoulombLimitAndKeepsTheSpringThere) {
  const auto law = makeTangentialContactLaw("mindlin", undamped());
  const PairProperties p = glassBeads();
  const Vec3 n(0, 0, 1), vt(0, 1.0, 0);
  const double overlap = 1e-5, dt = 1e-6, fn = 1e-3;  // k_t * 1 um = 10 N, far above mu F_n = 5e-4 N
  Vec3 spring = Vec3::Zero();
  const Vec3 f = law->force(vt, n, normal(fn), overlap, p, dt, spring);
  EXPECT_NEAR(f.norm(), 0.5 * fn, 1e-15);
  EXPECT_LT(f.y(), 0.0);  // against the sliding
  const double kt = 8.0 * 4e9 * std::sqrt(0.01 * overlap);
  EXPECT_NEAR(spring.norm() * kt, 0.5 * fn, 1e-12);
  // Reversing the motion: the spring unloads elastically from the limit (no jump to -mu F_n).
  const Vec3 back = law->force(Vec3(0, -1e-6, 0), n, normal(fn), overlap, p, dt, spring);
  EXPECT_NEAR(back.y(), -0.5 * fn + kt * 1e-12, 1e-12);
}

TEST(LinearTangentialLaw, StiffnessIsTheRatioOfTheNormalOne) {
  ContactParameters c = undamped();
  c.tangential_stiffness_ratio = 2.0 / 7.0;
  const auto law = makeTangentialContactLaw("linear", c);
  PairProperties p = glassBeads();
  Vec3 spring = Vec3::Zero();
  const double kn = 7e5;
  const Vec3 f = law->force(Vec3(0, 0, 2e-3), Vec3(1, 0, 0), normal(1e6, kn), 1e-5, p, 1e-6, spring);
  EXPECT_NEAR(f.z(), -2e5 * 2e-9, 1e-18);
}

TEST(MindlinTangentialLaw, TheSpringTurnsWithTheContactPlaneAtItsLength) {
  // A sticking contact whose normal turned by 10 degrees about y: the stored displacement is taken into
  // the new tangent plane at its old length (Cundall-Strack's objective rotation), not shortened by the
  // projection, and the force is the spring's on that turned displacement. The turn is the laws' shared
  // step ahead of force() (the DEM pair loop takes it in a pass of its own, evaluateContact before the
  // laws).
  const auto law = makeTangentialContactLaw("mindlin", undamped());
  const PairProperties p = glassBeads();
  const double overlap = 1e-5, fn = 1e6, angle = 10.0 * M_PI / 180.0;
  Vec3 spring(2e-9, 0.0, 0.0);
  const Vec3 n(std::sin(angle), 0.0, std::cos(angle));
  spring = TangentialContactLaw::turnedOntoTangentPlane(spring, n);
  const Vec3 f = law->force(Vec3::Zero(), n, normal(fn), overlap, p, 1e-6, spring);
  EXPECT_NEAR(spring.norm(), 2e-9, 1e-23);
  EXPECT_NEAR(spring.dot(n), 0.0, 1e-24);
  const Vec3 turned = 2e-9 * Vec3(std::cos(angle), 0.0, -std::sin(angle));
  EXPECT_NEAR((spring - turned).norm(), 0.0, 1e-23);
  const double kt = 8.0 * 4e9 * std::sqrt(0.01 * overlap);
  EXPECT_NEAR((f + kt * turned).norm(), 0.0, 1e-12 * kt * 2e-9);
}

TEST(MindlinTangentialLaw, TakesTheContactRadiusFromTheHertzLaw) {
  // Hertz's response against its closed forms (K = 4/3 E* sqrt(R*): F = K d^1.5, k = 1.5 K d^0.5,
  // E = 0.4 K d^2.5, Johnson 1985 ch. 4) with the contact radius a = sqrt(R* d) it gives on; the
  // Mindlin law's force from that radius is its force from sqrt(R* d) taken itself.
  const HertzLaw hertz(undamped());
  const auto law = makeTangentialContactLaw("mindlin", undamped());
  PairProperties p = glassBeads();
  p.effective_modulus = 3e10;
  for (const double overlap : {1e-7, 1e-5, 3e-4}) {
    const NormalResponse r = hertz.respond(overlap, 0.0, p);
    const double K = 4.0 / 3.0 * 3e10 * std::sqrt(0.01);
    EXPECT_NEAR(r.contact_radius, std::sqrt(0.01 * overlap), 1e-14 * std::sqrt(0.01 * overlap)) << overlap;
    EXPECT_NEAR(r.force, K * std::pow(overlap, 1.5), 1e-14 * K * std::pow(overlap, 1.5)) << overlap;
    EXPECT_NEAR(r.stiffness, 1.5 * K * std::sqrt(overlap), 1e-14 * K * std::sqrt(overlap)) << overlap;
    EXPECT_NEAR(r.elastic_energy, 0.4 * K * std::pow(overlap, 2.5), 1e-14 * K * std::pow(overlap, 2.5)) << overlap;
    Vec3 s1 = Vec3(1e-9, 0.0, 0.0), s2 = s1;
    const Vec3 vt(2e-3, 1e-3, 0.0), n(0.0, 0.0, 1.0);
    const Vec3 from_hertz = law->force(vt, n, r, overlap, p, 1e-6, s1);
    const Vec3 own = law->force(vt, n, normal(r.force), overlap, p, 1e-6, s2);
    EXPECT_NEAR((from_hertz - own).norm(), 0.0, 1e-14 * own.norm()) << overlap;
    EXPECT_NEAR((s1 - s2).norm(), 0.0, 1e-14 * s2.norm()) << overlap;
  }
}
