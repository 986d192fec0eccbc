// Each of the guard's triggers on its own, in a running solver: a healthy elastic column runs to its end
// untouched, and a column corrupted in one way at one history sample is stopped at the next step with a
// message that names the cause, the particle and the step, while the last good state is the sample
// before the corruption (finite, the corrupted particle as it was).
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <string>

#include "SolverFixtures.hpp"

using namespace landslide;

namespace {

constexpr double kCorruptAt = 0.05;  // s
constexpr std::size_t kParticle = 7;

// Applies `corrupt` to the solver at the first history sample at or after kCorruptAt.
struct Corrupter : SolverObserver {
  SphSolver* solver = nullptr;
  std::function<void(SphSolver&)> corrupt;
  double corrupted_at = -1.0;
  void history(const HistoryRecord& r) override {
    if (corrupted_at < 0.0 && r.time >= kCorruptAt && corrupt) {
      corrupted_at = r.time;
      corrupt(*solver);
    }
  }
};

SolverSettings column() {
  SolverSettings s = landslide::testing::flatColumn(2, 4.0, 4.0, 0.5);
  s.time.end = 0.15;
  return s;
}

struct Stopped {
  bool thrown = false;
  std::string message;
  double corrupted_at = -1.0;
  SolverState last_good;
  Vec3 healthy_velocity = Vec3::Zero(), healthy_position = Vec3::Zero();
  double healthy_density = 0.0;
};

Stopped runCorrupted(const std::function<void(SphSolver&)>& corrupt) {
  SphSolver solver(column());
  Corrupter c;
  c.solver = &solver;
  Stopped out;
  c.corrupt = [&](SphSolver& s) {
    out.healthy_velocity = s.particles().velocity[kParticle];
    out.healthy_position = s.particles().position[kParticle];
    out.healthy_density = s.particles().density[kParticle];
    corrupt(s);
  };
  try {
    solver.run(c);
  } catch (const NumericalFailure& e) {
    out.thrown = true;
    out.message = e.what();
  }
  out.corrupted_at = c.corrupted_at;
  out.last_good = solver.lastGoodState();
  return out;
}

// `named_particle`: the corrupted particle is the one the message names (a NaN spreads to its
// neighbours within the step, and a lower-numbered neighbour may be named first).
void expectStopped(const Stopped& s, const std::string& cause, bool named_particle = true) {
  std::printf("%s\n", s.message.c_str());
  ASSERT_TRUE(s.thrown) << "the guard missed: " << cause;
  EXPECT_NE(s.message.find(cause), std::string::npos) << s.message;
  EXPECT_NE(s.message.find("step"), std::string::npos) << s.message;
  if (named_particle)
    EXPECT_NE(s.message.find("at particle " + std::to_string(s.last_good.id[kParticle]) + " "), std::string::npos)
        << s.message;
  EXPECT_NE(s.message.find("t = "), std::string::npos) << s.message;
  // The last good state is the sample taken just before the corruption, and it is healthy.
  EXPECT_NEAR(s.last_good.time, s.corrupted_at, 1e-12);
  for (const auto& x : s.last_good.position) ASSERT_TRUE(x.allFinite());
  for (const auto& v : s.last_good.velocity) ASSERT_TRUE(v.allFinite());
  for (const auto& t : s.last_good.stress) ASSERT_TRUE(t.allFinite());
  EXPECT_NEAR((s.last_good.velocity[kParticle] - s.healthy_velocity).norm(), 0.0, 1e-15);
  EXPECT_NEAR((s.last_good.position[kParticle] - s.healthy_position).norm(), 0.0, 1e-15);
  EXPECT_NEAR(s.last_good.density[kParticle], s.healthy_density, 1e-12);
}

TEST(StateGuard, AHealthyColumnRunsToItsEndUntouched) {
  const Stopped s = runCorrupted([](SphSolver&) {});
  EXPECT_FALSE(s.thrown) << s.message;
  EXPECT_NEAR(s.last_good.time, 0.15, 1e-3);
}

TEST(StateGuard, NaNInTheStateIsCaught) {
  expectStopped(runCorrupted([](SphSolver& s) {
                  s.particles().velocity[kParticle].x() = std::numeric_limits<double>::quiet_NaN();
                }),
                "NaN or Inf in the particle state at particle", false);
}

TEST(StateGuard, AParticleLeavingTheDomainIsCaught) {
  expectStopped(runCorrupted([](SphSolver& s) { s.particles().position[kParticle].y() = s.guard().limits().upper.y() + 0.5; }),
                "particle left the domain at particle");
}

TEST(StateGuard, ADensityCollapseIsCaught) {
  expectStopped(runCorrupted([](SphSolver& s) {
                  s.particles().density[kParticle] = 0.1 * s.guard().limits().reference_density;
                }),
                "density");
}

TEST(StateGuard, ASpeedNearThePWaveSpeedIsCaught) {
  expectStopped(runCorrupted([](SphSolver& s) {
                  s.particles().velocity[kParticle].x() = 1.2 * s.guard().limits().max_speed;  // 0.6 c_p
                }),
                "half the P-wave speed");
}

TEST(StateGuard, ACollapsingTimeStepIsCaught) {
  // The time step is set by c_p and h; to collapse it without tripping another trigger first, the
  // floor is raised above the step the column takes.
  expectStopped(runCorrupted([](SphSolver& s) {
                  GuardLimits g = s.guard().limits();
                  g.min_time_step = 10.0 * s.timeStep();
                  s.setGuardLimits(g);
                }),
                "time step collapsed", false);
}

}  // namespace
