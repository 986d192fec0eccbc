// DEM numerical stability: strongly damped grains that come to rest at the solver's own step, the
// time-step fraction swept up to and past the velocity-Verlet limit on a dense, gravity-loaded bed (the
// run stays bounded or the guard stops it: never a silent blow-up), a
// cube-like super-quadric coming to rest on its face at the height its semi-axis gives, and a run
// that is bitwise the same for one and two threads, and after its state is restored into a new solver.
#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include "landslide/dem/DemSolver.hpp"
#include "landslide/dem/ParticleDistribution.hpp"

using namespace landslide;
using namespace landslide::dem;

namespace {
DemParticles denseBed(int n, double radius, double density, std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1, 1);
  DemParticles p;
  const double pitch = 2.0 * 0.995 * radius;
  for (int j = 0; j < n; ++j)
    for (int k = 0; k < n; ++k)
      for (int i = 0; i < n; ++i) {
        const auto id = p.add(SuperQuadric::sphere(radius), density,
                              Vec3((i + 0.5) * pitch, (j + 0.5) * pitch, (k + 0.5) * pitch));
        p.velocity[id] = 0.01 * Vec3(u(rng), u(rng), u(rng));
      }
  return p;
}

// 1 cm super-quadrics, n = 4, axes 1 : 0.8 : 0.6, sizes +-20%.
ParticleDistribution blockyEllipsoids() {
  ParticleDistribution d;
  d.spheres = false;
  d.diameter = 0.01;
  d.size_spread = 0.2;
  d.aspect_b = 0.8;
  d.aspect_c = 0.6;
  d.blockiness = 4.0;
  return d;
}

// The settling assembly of the determinism tests: ~150 such grains on a lattice in a 0.06 m box,
// periodic in z over 0.03 m, with floor and side walls.
DemParticles settlingGrains() {
  std::mt19937 rng(9);
  DemParticles p;
  fillLattice(p, blockyEllipsoids(), Vec3::Zero(), Vec3(0.06, 0.2, 0.03), 150, rng);
  return p;
}
DemSettings settlingSettings() {
  DemSettings s;
  s.contact.normal_stiffness = 2e4;
  s.periodic_z = true;
  s.width = 0.03;
  return s;
}
void addBoxWalls(DemSolver& solver) {
  solver.addPlane({"floor", Vec3::Zero(), Vec3::UnitY(), true});
  solver.addPlane({"left", Vec3::Zero(), Vec3::UnitX(), true});
  solver.addPlane({"right", Vec3(0.06, 0, 0), -Vec3::UnitX(), true});
}
// Grains whose position, orientation or angular momentum differ at all (bitwise identity is the
// claim of the tests that use it, so exact comparison).
std::size_t differingGrains(const DemParticles& a, const DemParticles& b) {
  std::size_t differ = 0;
  for (std::size_t i = 0; i < a.size(); ++i)
    differ += a.position[i] != b.position[i] || a.orientation[i].coeffs() != b.orientation[i].coeffs() ||
              a.angular_momentum[i] != b.angular_momentum[i];
  return differ;
}

struct Outcome {
  bool guard_stopped = false;
  double max_kinetic = 0.0;
};

Outcome runBed(double fraction) {
  DemSettings s;
  s.contact.normal_stiffness = 1e5;
  s.contact.restitution = 0.9;
  s.contact.friction = 0.5;
  s.time_step_fraction = fraction;
  const int n = 6;
  const double r = 0.005, L = n * 2.0 * 0.995 * r;
  DemSolver solver(s, denseBed(n, r, 2500.0, 3));
  solver.addPlane({"floor", Vec3::Zero(), Vec3::UnitY(), true});
  for (int a = 0; a < 3; a += 2) {
    Vec3 e = Vec3::Zero();
    e[a] = 1.0;
    solver.addPlane({"lo", Vec3::Zero(), e, true});
    solver.addPlane({"hi", L * e, -e, true});
  }
  Outcome o;
  try {
    for (int step = 0; step < 2000; ++step) {
      solver.step();
      o.max_kinetic = std::max(o.max_kinetic, solver.kineticEnergy());
    }
  } catch (const NumericalFailure&) {
    o.guard_stopped = true;
  }
  return o;
}
}  // namespace

TEST(DemStability, TimeStepFractionSweptPastTheLimitIsStableOrStoppedByTheGuard) {
  // Reference: the bed's kinetic energy at the default fraction (its settling under gravity).
  const Outcome reference = runBed(0.1);
  ASSERT_FALSE(reference.guard_stopped);
  double largest_stable = 0.0, previous = 0.0;  // the largest fraction with every smaller one stable
  for (double f : {0.05, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.8, 1.0, 1.5}) {
    const Outcome o = runBed(f);
    const bool bounded = !o.guard_stopped && o.max_kinetic < 3.0 * reference.max_kinetic;
    std::printf("time_step_fraction %.2f: %s (max kinetic energy %.3g J, reference %.3g J)\n", f,
                o.guard_stopped ? "stopped by the guard" : (bounded ? "stable" : "UNBOUNDED"), o.max_kinetic,
                reference.max_kinetic);
    // Never an unbounded run that the guard let through.
    EXPECT_TRUE(o.guard_stopped || bounded) << f;
    if (bounded && largest_stable >= previous) largest_stable = f;
    previous = bounded ? f : 1e9;
    if (f <= 0.3) EXPECT_TRUE(bounded) << "the scene allows dem.time_step_fraction up to 0.3; " << f << " must be stable";
  }
  EXPECT_GE(largest_stable, 0.3);
  std::printf("largest stable DEM time-step fraction measured: %.2f\n", largest_stable);
}

namespace {
// The median grain speed of 150 spheres (1 cm +-10%, linear law, restitution e, friction 0.5) poured
// from a lattice into the settling box above (6 cm, periodic over 3 cm), after 0.8 s under gravity;
// `fraction` 0: the solver's own step. The median, as a grain or two still roll along the frictional
// floor of a bed at rest.
double settledMedianSpeed(double e, double fraction) {
  ParticleDistribution d;
  d.size_spread = 0.1;
  std::mt19937 rng(5);
  DemParticles p;
  fillLattice(p, d, Vec3::Zero(), Vec3(0.06, 0.5, 0.03), 150, rng);
  DemSettings s = settlingSettings();
  s.contact.normal_stiffness = 5e4;
  s.contact.restitution = e;
  s.contact.friction = 0.5;
  s.time_step_fraction = 0.1;  // the scenes' default
  if (fraction > 0.0) s.time_step = fraction * DemSolver(s, p).collisionTime();
  DemSolver solver(s, std::move(p));
  addBoxWalls(solver);
  while (solver.time() < 0.8) solver.step();
  std::vector<double> v;
  for (const Vec3& u : solver.particles().velocity) v.push_back(u.norm());
  std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
  return v[v.size() / 2];
}
}  // namespace

// A bed of strongly damped grains must come to rest. At 0.1 of the collision time the linear law's
// dashpot at restitution 0.1 (damping ratio 1.24) is past its explicit limit and the bed boils (it did in
// the column collapse: ~5 mm/s for seconds, and the column ran out 1.6 L0 instead of 1.46); at the
// solver's own step (the law's largest stable fraction, 0.05 / zeta) it comes to rest as one at 0.5 does.
TEST(DemStability, StronglyDampedGrainsComeToRestAtTheSolversOwnStep) {
  const double calm = settledMedianSpeed(0.5, 0.1), boiling = settledMedianSpeed(0.1, 0.1);
  std::printf("median speed after 0.8 s at 0.1 t_c: e = 0.5 %.3g m/s, e = 0.1 %.3g m/s\n", calm, boiling);
  EXPECT_LT(calm, 1e-4);
  EXPECT_GT(boiling, 1e-3) << "0.1 t_c is expected past the dashpot's limit at e = 0.1";
  for (double e : {0.1, 0.05}) {
    const double own = settledMedianSpeed(e, 0.0);
    std::printf("e = %.2f at the solver's step: %.3g m/s\n", e, own);
    EXPECT_LT(own, 1e-4) << e;
  }
}

TEST(DemStability, CubeLikeSuperQuadricRestsOnItsFaceAtItsSemiAxis) {
  DemSettings s;
  const double a = 0.01, n = 8.0, density = 2500.0;
  const SuperQuadric cube(Vec3::Constant(a), n);
  const double m = density * cube.volume();
  s.contact.normal_stiffness = 1e5;
  s.contact.friction = 0.5;
  // The scenes' rest rule: kinetic energy below 1e-4 m g d.
  s.rest_kinetic_energy = 1e-4 * m * 9.81 * 2.0 * a;
  DemParticles p;
  // Dropped from 2 mm above the floor, tilted by 5 degrees: it must settle flat on a face.
  p.add(cube, density, Vec3(0, a + 0.002, 0), Quat(Eigen::AngleAxisd(5.0 * M_PI / 180, Vec3(1, 0, 1).normalized())));
  DemSolver solver(s, std::move(p));
  solver.addPlane({"floor", Vec3::Zero(), Vec3::UnitY(), true});
  const bool rest = solver.runUntilRest(3.0, [](const DemSolver&) {});
  std::printf("rest %d after %.3f s, kinetic energy %.3g J\n", rest, solver.time(), solver.kineticEnergy());
  ASSERT_TRUE(rest);
  // Centre height a less the static overlap of its weight on the contacts (m g / k in all).
  const double expected = a - m * 9.81 / s.contact.normal_stiffness;
  const double y = solver.particles().position[0].y();
  EXPECT_NEAR(y, expected, 0.005 * a);
  // The face is down: the body y axis (or another axis) is vertical.
  const Mat3 R = solver.particles().orientation[0].toRotationMatrix();
  EXPECT_GT(R.cwiseAbs().row(1).maxCoeff(), std::cos(0.5 * M_PI / 180));
  std::printf("cube-like super-quadric at rest: centre %.6f m (a - mg/k = %.6f m), %zu wall contacts\n", y, expected,
              solver.diagnostics().wall_contacts);
}

TEST(DemStability, SuperQuadricAssemblyIsBitwiseTheSameOnOneAndTwoThreads) {
  auto run = [](int threads) {
    omp_set_num_threads(threads);
    DemSolver solver(settlingSettings(), settlingGrains());
    addBoxWalls(solver);
    for (int k = 0; k < 4000; ++k) solver.step();
    return solver.particles();
  };
  const int saved = omp_get_max_threads();
  const DemParticles one = run(1), two = run(2);
  omp_set_num_threads(saved);
  ASSERT_EQ(one.size(), two.size());
  EXPECT_EQ(differingGrains(one, two), 0u);
}

// A restart's core: the state of a frictional super-quadric assembly in the middle of settling, put
// into a freshly built solver, carries on exactly as the original does (forces, tangential springs,
// rolling history and quaternions all in the state); a solver with other walls refuses it.
TEST(DemStability, SuperQuadricStateRestoredIntoAFreshSolverGoesOnBitwise) {
  DemSettings s = settlingSettings();
  s.rolling_law = "elastic_plastic";
  s.contact.rolling_friction = 0.1;
  DemSolver original(s, settlingGrains());
  addBoxWalls(original);
  // Until the pile is forming (grains fall from the lattice for ~0.1 s first).
  for (int k = 0; k < 20000 && original.diagnostics().pair_contacts < 40; ++k) original.step();
  std::printf("state taken at step %llu, t = %.4f s, %zu pair contacts\n",
              static_cast<unsigned long long>(original.stepCount()), original.time(),
              original.diagnostics().pair_contacts);
  const DemState saved = original.state();
  ASSERT_GE(saved.pair_contacts.size(), 40u) << "the grains must be in contact";

  DemSolver fresh(s, DemParticles{});
  addBoxWalls(fresh);
  fresh.restore(saved);
  for (int k = 0; k < 3000; ++k) {
    original.step();
    fresh.step();
  }
  EXPECT_EQ(fresh.stepCount(), original.stepCount());
  const DemParticles &a = original.particles(), &b = fresh.particles();
  ASSERT_EQ(a.size(), b.size());
  EXPECT_EQ(differingGrains(a, b), 0u);

  DemSolver other(s, DemParticles{});
  other.addPlane({"floor", Vec3::Zero(), Vec3::UnitY(), true});
  EXPECT_THROW(other.restore(saved), std::invalid_argument);
}

// The broad phase's Verlet skin is a cost, never a force: the same settling assembly with no skin
// (candidate pairs rebuilt every step) and with half a bounding radius of skin is bitwise the same,
// and the skin did rebuild its list less often.
TEST(DemStability, VerletSkinOfTheCandidatePairsChangesNoTrajectory) {
  auto run = [](double skin, std::uint64_t& rebuilds) {
    DemSettings s = settlingSettings();
    s.rolling_law = "elastic_plastic";
    s.contact.rolling_friction = 0.1;
    s.neighbour_skin = skin;
    DemSolver solver(s, settlingGrains());
    addBoxWalls(solver);
    for (int k = 0; k < 6000; ++k) solver.step();
    rebuilds = solver.pairListRebuilds();
    return solver.particles();
  };
  std::uint64_t rebuilds_none = 0, rebuilds_skin = 0;
  const DemParticles none = run(0.0, rebuilds_none), skin = run(0.5, rebuilds_skin);
  std::printf("candidate-pair rebuilds in 6000 steps: %llu without skin, %llu with 0.5 r\n",
              static_cast<unsigned long long>(rebuilds_none), static_cast<unsigned long long>(rebuilds_skin));
  EXPECT_LT(rebuilds_skin, rebuilds_none / 10);
  ASSERT_EQ(none.size(), skin.size());
  EXPECT_EQ(differingGrains(none, skin), 0u);
}

// The peak-fraction rest criterion on a sphere bouncing to rest on a floor (e = 0.5): the run ends once
// the kinetic energy has stayed below the fraction of its peak (the first impact) for rest_time, not
// before; and a run restored from a state taken between the bounces (the peak is in the state) ends at
// the same step.
namespace {
// A 1 cm sphere dropped 4.5 cm onto a frictionless floor (linear contacts, e = 0.5), with only the
// peak-fraction rest rule (`fraction` of the peak kinetic energy for 0.02 s; 0: no rule at all).
DemSolver bouncingSphere(double fraction) {
  DemSettings s;
  s.normal_law = "linear";
  s.tangential_law = "linear";
  s.contact.normal_stiffness = 1e4;
  s.contact.restitution = 0.5;
  s.contact.friction = 0.0;
  s.wall_friction = 0.0;
  s.gravity = Vec3(0.0, -9.81, 0.0);
  s.rest_kinetic_energy = 1e-300;  // the per-particle rule off
  s.rest_time = 0.02;
  s.rest_peak_kinetic_energy_fraction = fraction;
  DemParticles p;
  p.add(SuperQuadric::sphere(0.005), 2500.0, Vec3(0.0, 0.05, 0.0));
  DemSolver solver(s, std::move(p));
  solver.addPlane({"floor", Vec3::Zero(), Vec3::UnitY(), true});
  return solver;
}
}  // namespace

TEST(DemStability, RestAtAFractionOfThePeakKineticEnergyAndItsRestart) {
  auto make = [] { return bouncingSphere(1e-3); };
  const double rest_time = 0.02;
  DemSolver solver = make();
  double peak = 0.0, below_since = -1.0;
  DemState mid;
  bool have_mid = false;
  const bool rested = solver.runUntilRest(2.0, [&](const DemSolver& d) {
    const double ke = d.kineticEnergy();
    peak = std::max(peak, ke);
    if (ke < 1e-3 * peak) {
      if (below_since < 0.0) below_since = d.time();
    } else {
      below_since = -1.0;
    }
    if (!have_mid && d.time() > 0.2) {  // after the first bounces, before rest
      mid = d.state();
      have_mid = true;
    }
  });
  ASSERT_TRUE(rested);
  ASSERT_TRUE(have_mid);
  std::printf("peak kinetic energy %.4g J; below a thousandth of it from t = %.4f s, at rest at t = %.4f s\n", peak,
              below_since, solver.time());
  EXPECT_GT(below_since, 0.2);  // the sphere bounced (peak at the first impact, ~0.1 s) before settling
  EXPECT_NEAR(solver.time() - below_since, rest_time, 2.0 * solver.timeStep());
  EXPECT_LT(solver.kineticEnergy(), 1e-3 * peak);
  EXPECT_NEAR(mid.peak_kinetic_energy, peak, 1e-12 * peak);

  DemSolver again = make();
  again.restore(mid);
  ASSERT_TRUE(again.continueUntilRest(2.0, [](const DemSolver&) {}));
  EXPECT_EQ(again.stepCount(), solver.stepCount());
}

// The same rule turned on part way (a set-up's run-out after its settling): the peak is kept while the
// rule is off, so the run comes to rest at the very step of a run with the rule on from the start.
TEST(DemStability, RestRuleTurnedOnLaterMeasuresAgainstThePeakSinceTheStart) {
  DemSolver throughout = bouncingSphere(1e-3);
  ASSERT_TRUE(throughout.runUntilRest(2.0, [](const DemSolver&) {}));
  DemSolver later = bouncingSphere(0.0);
  while (later.time() < 0.2) later.step();  // past the first impact, the peak, with the rule off
  ASSERT_FALSE(later.atRest());
  later.setRestPeakKineticEnergyFraction(1e-3);
  ASSERT_TRUE(later.continueUntilRest(2.0, [](const DemSolver&) {}));
  std::printf("at rest at t = %.4f s with the rule on throughout, %.4f s turned on at 0.2 s\n", throughout.time(),
              later.time());
  EXPECT_EQ(later.stepCount(), throughout.stepCount());
}

TEST(DemStability, AFreeSpinTurnsTheGrainByTheAngleOfItsAngularVelocity) {
  // A sphere spinning in free space (no gravity, no walls) about a fixed axis: after t its orientation
  // is the rotation by |w| t about w, whichever way drift() composes the per-step turns (the series
  // for a small step's angle, sin and cos for a large one).
  for (const double dt : {1e-5, 4.5e-4, 2e-3}) {
    DemSettings s;
    s.gravity = Vec3::Zero();
    s.time_step = dt;
    const Vec3 w = 40.0 * Vec3(1.0, 2.0, 2.0) / 3.0;  // |w| = 40 rad/s: 2e-4, 9e-3 (the series at its most) or 4e-2 rad a half step
    DemParticles p;
    p.add(SuperQuadric::sphere(0.01), 2500.0, Vec3::Zero(), Quat::Identity());
    p.angular_momentum[0] = p.inertia[0].x() * w;
    p.angular_velocity[0] = w;
    DemSolver solver(s, std::move(p));
    const int steps = 1000;
    for (int k = 0; k < steps; ++k) solver.step();
    const Quat expected(Eigen::AngleAxisd(w.norm() * steps * dt, w.normalized()));
    EXPECT_NEAR(solver.particles().orientation[0].angularDistance(expected), 0.0, 1e-10) << "dt " << dt;
    EXPECT_NEAR((solver.particles().angular_velocity[0] - w).norm(), 0.0, 1e-12) << "dt " << dt;
  }
}
