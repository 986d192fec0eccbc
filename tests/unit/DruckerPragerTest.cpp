// Single-point tests of the Drucker-Prager return mapping against closed forms.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "landslide/geomech/DruckerPragerModel.hpp"

using namespace landslide;

namespace {

double tauOf(const Mat3& s) {
  const double P = -s.trace() / 3.0;
  const Mat3 S = s + P * Mat3::Identity();
  return std::sqrt(0.5 * (S.array() * S.array()).sum());
}
double pressureOf(const Mat3& s) { return -s.trace() / 3.0; }

MaterialParameters soil(double c, double phi, double psi, double h = 0.0) {
  MaterialParameters m;
  m.cohesion = c;
  m.friction_angle = phi;
  m.dilatancy_angle = psi;
  m.hardening = h;
  return m;
}

TEST(DruckerPrager, PlaneStrainCalibrationOfEq8) {
  // Hand values for phi = 20 deg: tan = 0.3639702, sqrt(9 + 12 tan^2) = 3.2541828.
  EXPECT_NEAR(planeStrainAlpha(20.0), 0.3355409, 1e-6);
  EXPECT_NEAR(planeStrainK(1000.0, 20.0), 921.8905, 1e-3);
  EXPECT_NEAR(planeStrainAlpha(0.0), 0.0, 1e-15);
  EXPECT_NEAR(planeStrainK(1000.0, 0.0), 1000.0, 1e-9);  // Tresca/von Mises limit: k = c
}

TEST(DruckerPrager, SimpleShearPlateausAtKPlusAlphaP) {
  // beta = 0: no dilatancy, so P stays at the confining pressure and tau plateaus at k + alpha P.
  const MaterialParameters m = soil(10e3, 20.0, 0.0);
  DruckerPragerModel model(m);
  const double P0 = 100e3;
  Mat3 stress = -P0 * Mat3::Identity();
  Mat3 L = Mat3::Zero();
  L(0, 1) = 1.0;  // engineering shear rate 1/s
  const double dt = 1e-6;
  const double plateau = model.coefficients().k + model.coefficients().alpha * P0;
  const double G = m.shearModulus();
  double gamma = 0.0, eps_p = 0.0;
  bool yielded = false;
  for (int i = 0; i < 4000; ++i) {
    const PlasticIncrement inc = model.update(stress, L, dt, eps_p);
    eps_p += inc.shear;
    gamma += dt;
    const double tau = tauOf(stress);
    if (inc.shear == 0.0) {
      EXPECT_FALSE(yielded) << "elastic again after yielding under monotonic shear";
      EXPECT_NEAR(tau, G * gamma, 1e-6 * G * gamma);  // elastic branch: tau = G gamma
    } else {
      yielded = true;
      EXPECT_NEAR(tau, plateau, 1e-9 * plateau);
    }
    EXPECT_NEAR(pressureOf(stress), P0, 1e-9 * P0);
  }
  EXPECT_TRUE(yielded);
  // Plastic shear strain = total minus elastic part at the plateau.
  EXPECT_NEAR(eps_p, gamma - plateau / G, 1e-6 * gamma);
}

TEST(DruckerPrager, ReturnedStressLiesOnTheYieldSurface) {
  const MaterialParameters m = soil(5e3, 30.0, 10.0, 1e5);
  DruckerPragerModel model(m);
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> u(-5e5, 5e5);
  int smooth = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    Mat3 s;
    for (int i = 0; i < 3; ++i)
      for (int j = i; j < 3; ++j) s(i, j) = s(j, i) = u(rng);
    s -= 3e5 * Mat3::Identity();  // mostly compressive
    const double eps_p = 0.01;
    const bool outside = model.yieldFunction(s, eps_p) > 0.0;
    Mat3 r = s;
    const PlasticIncrement inc = model.returnMap(r, eps_p);
    if (!outside) {
      EXPECT_EQ(inc.shear, 0.0);
      EXPECT_TRUE(r.isApprox(s));
      continue;
    }
    EXPECT_GT(inc.shear, 0.0);
    if (tauOf(r) > 0.0) {
      ++smooth;
      // On the surface, with hardening from this step's plastic strain, to round-off.
      const double scale = model.coefficients().k + m.hardening * (eps_p + inc.shear) +
                           model.coefficients().alpha * pressureOf(r);
      EXPECT_NEAR(model.yieldFunction(r, eps_p + inc.shear), 0.0, 1e-12 * scale);
      // The deviatoric direction is kept (radial return in the deviatoric plane).
      const Mat3 Se = s + pressureOf(s) * Mat3::Identity();
      const Mat3 Sr = r + pressureOf(r) * Mat3::Identity();
      EXPECT_NEAR((Se.normalized() - Sr.normalized()).norm(), 0.0, 1e-12);
    }
  }
  EXPECT_GT(smooth, 100);
}

TEST(DruckerPrager, ClosedFormMultiplierWithHardeningAndDilatancy) {
  const MaterialParameters m = soil(8e3, 25.0, 15.0, 2e6);
  DruckerPragerModel model(m);
  const auto& dp = model.coefficients();
  const double G = m.shearModulus(), K = m.bulkModulus(), h = m.hardening;
  Mat3 s = -50e3 * Mat3::Identity();
  s(0, 1) = s(1, 0) = 80e3;
  const double Pe = 50e3, tau_e = 80e3, eps_p = 0.02;
  const double f = tau_e - dp.alpha * Pe - (dp.k + h * eps_p);
  ASSERT_GT(f, 0.0);
  const double dl = f / (G + dp.alpha * dp.beta * K + h);  // eq. 15
  const PlasticIncrement inc = model.returnMap(s, eps_p);
  EXPECT_NEAR(inc.shear, dl, 1e-12 * dl);
  EXPECT_NEAR(tauOf(s), tau_e - G * dl, 1e-9 * tau_e);           // eq. 14, deviatoric
  EXPECT_NEAR(pressureOf(s), Pe + K * dp.beta * dl, 1e-9 * Pe);  // eq. 14, volumetric
  EXPECT_NEAR(inc.von_mises, dl / std::sqrt(3.0), 1e-15);
  // Hardening raised the strength: the new state is on the surface of k + h (eps_p + dl).
  EXPECT_NEAR(tauOf(s), dp.k + h * (eps_p + dl) + dp.alpha * pressureOf(s), 1e-9 * tau_e);
}

TEST(DruckerPrager, ApexReturnReleasesDeviatorAndReturnsPressureToApex) {
  const MaterialParameters m = soil(3e3, 20.0, 20.0);
  DruckerPragerModel model(m);
  const auto& dp = model.coefficients();
  // Strong hydrostatic tension with a small deviator: 1 - dl G / tau_e <= 0 (eq. 16).
  Mat3 s = 40e3 * Mat3::Identity();
  s(0, 1) = s(1, 0) = 1e3;
  const PlasticIncrement inc = model.returnMap(s, 0.0);
  EXPECT_GT(inc.shear, 0.0);
  EXPECT_NEAR(tauOf(s), 0.0, 1e-9);
  EXPECT_NEAR(pressureOf(s), -dp.k / dp.alpha, 1e-9 * dp.k / dp.alpha);
  EXPECT_NEAR(model.yieldFunction(s, 0.0), 0.0, 1e-9 * dp.k);
}

TEST(DruckerPrager, ElasticInsideTheCone) {
  DruckerPragerModel model(soil(3e3, 20.0, 20.0));
  Mat3 s = -100e3 * Mat3::Identity();
  s(0, 1) = s(1, 0) = 10e3;
  const Mat3 before = s;
  const PlasticIncrement inc = model.returnMap(s, 0.0);
  EXPECT_EQ(inc.shear, 0.0);
  EXPECT_TRUE(s.isApprox(before));
}

TEST(DruckerPrager, CohesionChangeBetweenStages) {
  DruckerPragerModel model(soil(1e6, 20.0, 20.0));
  model.setCohesion(3e3);
  EXPECT_NEAR(model.coefficients().k, planeStrainK(3e3, 20.0), 1e-9);
}

}  // namespace
