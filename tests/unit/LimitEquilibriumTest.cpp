// Bishop's simplified method against published factors of safety and closed forms.
#include <gtest/gtest.h>

#include <cmath>

#include "landslide/geomech/LimitEquilibrium.hpp"

using namespace landslide;

namespace {

SlopeGeometry twoToOne(double base = 0.0) {
  SlopeGeometry g;
  g.surface = {{0, 10}, {20, 10}, {40, 0}, {70, 0}};
  g.base = base;
  return g;
}

TEST(Bishop, GriffithsAndLane1999SlopeFactorOfSafety) {
  // Griffiths & Lane (1999), example 1: 2:1, H = 10 m, phi = 20 deg, c = 10 kPa, gamma = 20 kN/m^3,
  // foundation at toe level. Bishop's method gives F = 1.38 (their FE strength reduction: 1.4).
  const CriticalCircle c = findCriticalCircle(twoToOne(), {20e3, 10e3, 20.0});
  EXPECT_NEAR(c.factor_of_safety, 1.38, 0.02);
  // A toe circle: it exits near the toe at x = 40.
  EXPECT_NEAR(c.circle.xc, 40.0, 3.0);
}

TEST(Bishop, FrictionalInfiniteSlopeLimit) {
  // Cohesionless soil: the critical surface is a shallow slide parallel to the face, F -> tan(phi)/tan(beta).
  const CriticalCircle c = findCriticalCircle(twoToOne(), {20e3, 0.0, 30.0});
  EXPECT_NEAR(c.factor_of_safety, std::tan(30.0 * M_PI / 180.0) / 0.5, 0.03);
}

TEST(Bishop, FactorOfSafetyScalesWithStrengthWhenFrictionless) {
  // phi = 0: F is linear in c for a fixed circle (the method is exact moment equilibrium).
  const SlipCircle circle{38.0, 25.0, 25.5};
  const auto F1 = bishopFactorOfSafety(twoToOne(), circle, {20e3, 10e3, 0.0});
  const auto F2 = bishopFactorOfSafety(twoToOne(), circle, {20e3, 25e3, 0.0});
  ASSERT_TRUE(F1 && F2);
  EXPECT_NEAR(*F2 / *F1, 2.5, 1e-9);
}

TEST(Bishop, MirroredSlopeHasTheSameFactorOfSafety) {
  SlopeGeometry right = twoToOne(), left;
  for (auto it = right.surface.rbegin(); it != right.surface.rend(); ++it) left.surface.push_back({70 - it->first, it->second});
  const SoilStrength s{20e3, 10e3, 20.0};
  EXPECT_NEAR(findCriticalCircle(left, s).factor_of_safety, findCriticalCircle(right, s).factor_of_safety, 0.005);
}

TEST(Bishop, CircleOutsideTheSoilIsRejected) {
  EXPECT_FALSE(bishopFactorOfSafety(twoToOne(), {35.0, 40.0, 5.0}, {20e3, 10e3, 20.0}).has_value());
}

}  // namespace
