// The elastic-plastic rolling spring (Ai et al. 2011, type C without damping) against its definition:
// below saturation the torque is -k_r times the relative rotation, k_r = 2.25 mu_r^2 k_n R*^2, built up
// step by step; at saturation it is capped at mu_r R* F_n and unloads elastically from the cap.
#include <gtest/gtest.h>

#include "landslide/dem/RollingResistanceLaw.hpp"

using namespace landslide;
using namespace landslide::dem;

namespace {

PairProperties rollingGrains() {
  PairProperties p;
  p.effective_radius = 0.005;  // m
  p.rolling_friction = 0.1;
  return p;
}

}  // namespace

TEST(ElasticPlasticRollingLaw, BelowSaturationTheTorqueIsTheSpringOfTheRelativeRotation) {
  const auto law = makeRollingResistanceLaw("elastic_plastic");
  const PairProperties p = rollingGrains();
  const double kn = 2e6, fn = 10.0, dt = 1e-5;         // N/m, N, s
  const double kr = 2.25 * 0.1 * 0.1 * kn * 0.005 * 0.005;  // 1.125 N m / rad
  const double limit = 0.1 * 0.005 * fn;                     // 5e-3 N m
  const Vec3 w(0.0, 0.0, 2.0), n(0.0, 1.0, 0.0);             // rolling about z at 2 rad/s
  Vec3 spring = Vec3::Zero();
  for (int step = 1; step <= 20; ++step) {
    const Vec3 t = law->torque(w, n, fn, kn, p, dt, spring);
    const double rotation = 2.0 * dt * step;  // rad
    ASSERT_NEAR(t.z(), -kr * rotation, 1e-12 * kr * rotation) << "step " << step;
    ASSERT_NEAR(t.x(), 0.0, 1e-30);
  }
  EXPECT_LT(spring.norm(), 0.1 * limit);  // 0.4 mrad: still below a tenth of saturation
  // Reversing the rotation unwinds the spring by exactly what was wound.
  for (int step = 0; step < 20; ++step) law->torque(-w, n, fn, kn, p, dt, spring);
  EXPECT_NEAR(spring.norm(), 0.0, 1e-18);
}

TEST(ElasticPlasticRollingLaw, AtSaturationTheTorqueIsCappedAndUnloadsElasticallyFromTheCap) {
  const auto law = makeRollingResistanceLaw("elastic_plastic");
  const PairProperties p = rollingGrains();
  const double kn = 2e6, fn = 10.0, dt = 1e-3;
  const double kr = 2.25 * 0.1 * 0.1 * kn * 0.005 * 0.005;
  const double limit = 0.1 * 0.005 * fn;
  const Vec3 n(0.0, 1.0, 0.0);
  Vec3 spring = Vec3::Zero();
  Vec3 t = Vec3::Zero();
  for (int step = 0; step < 10; ++step) t = law->torque(Vec3(0.0, 0.0, 2.0), n, fn, kn, p, dt, spring);  // 20 mrad
  EXPECT_NEAR(t.norm(), limit, 1e-15);  // k_r * 20 mrad = 0.0225 N m, 4.5 times the cap
  EXPECT_LT(t.z(), 0.0);
  const Vec3 back = law->torque(Vec3(0.0, 0.0, -0.5), n, fn, kn, p, dt, spring);
  EXPECT_NEAR(back.z(), -limit + kr * 0.5 * dt, 1e-15);
  // No rolling friction, no torque.
  PairProperties free = p;
  free.rolling_friction = 0.0;
  Vec3 s2 = Vec3::Zero();
  EXPECT_NEAR(law->torque(Vec3(0.0, 0.0, 2.0), n, fn, kn, free, dt, s2).norm(), 0.0, 1e-30);
}
