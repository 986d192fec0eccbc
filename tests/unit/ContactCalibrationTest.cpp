// Calibration helpers against independent references: closed forms of the linear law (with and
// without the zero clamp on the force), the small-damping energy balance of the Hertz law, the
// classical Hertz impact, and the Rayleigh-wave speed from its own equation.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "landslide/dem/ContactCalibration.hpp"

using namespace landslide::dem;

namespace {

double bisection(const std::function<double(double)>& f, double lo, double hi) {
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    ((f(lo) < 0.0) == (f(mid) < 0.0) ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

// Simpson's rule on [a, b] with n (even) intervals.
double simpson(const std::function<double(double)>& f, double a, double b, int n) {
  const double h = (b - a) / n;
  double s = f(a) + f(b);
  for (int i = 1; i < n; ++i) s += (i % 2 ? 4.0 : 2.0) * f(a + i * h);
  return s * h / 3.0;
}

}  // namespace

TEST(ContactCalibration, LinearStiffnessFromOverlapAndCollisionTime) {
  const double m = 0.002, v = 1.5, d = 1e-4;
  const double k = linearStiffnessFromOverlap(m, v, d);
  // Undamped: peak overlap v / omega.
  EXPECT_NEAR(v / std::sqrt(k / m), d, 1e-15);
  const double e = 0.5, tc = 1e-3;
  const double k2 = linearStiffnessFromCollisionTime(m, tc, e);
  const double zeta = linearDampingRatioUnclamped(e);
  EXPECT_NEAR(linearCollisionTime(m, k2, zeta), tc, 1e-12);
}

TEST(ContactCalibration, LinearRestitutionIsSchwagerAndPoeschelsClosedForm) {
  // Without the clamp, e = exp(-zeta pi / sqrt(1 - zeta^2)). With it the contact ends when the force
  // (not the overlap) returns to zero, at omega t = pi - atan2(2 zeta omega, 1 - 2 zeta^2) in units of the
  // undamped frequency, and e = exp(-zeta t) (Schwager & Poeschel 2007, Granular Matter 9, 465).
  for (double zeta : {0.05, 0.2, 0.4, 0.6, 0.8}) {
    const double omega = std::sqrt(1.0 - zeta * zeta);
    const double t_end = (M_PI - std::atan2(2.0 * zeta * omega, 1.0 - 2.0 * zeta * zeta)) / omega;
    EXPECT_NEAR(linearRestitution(zeta), std::exp(-zeta * t_end), 1e-5) << "zeta " << zeta;
    const double e_unclamped = std::exp(-zeta * M_PI / omega);
    EXPECT_NEAR(linearDampingRatioUnclamped(e_unclamped), zeta, 1e-12);
    // The clamp ends the contact early, so less energy is lost: e higher than the unclamped form's.
    EXPECT_GT(linearRestitution(zeta), e_unclamped);
  }
  // And the damping ratio for a target e hits it (on the closed form, not on the integrator).
  for (double e : {0.9, 0.5, 0.2}) {
    const double zeta = linearDampingRatio(e);
    const double omega = std::sqrt(1.0 - zeta * zeta);
    EXPECT_NEAR(std::exp(-zeta * (M_PI - std::atan2(2.0 * zeta * omega, 1.0 - 2.0 * zeta * zeta)) / omega), e, 1e-5);
  }
  EXPECT_NEAR(linearRestitution(0.0), 1.0, 1e-9);
}

TEST(ContactCalibration, HertzRestitutionAtSmallDampingIsTheEnergyLostOnTheUndampedPath) {
  // In units m = K = v0 = 1 the undamped Hertz collision has x' = sqrt(1 - 4/5 x^(5/2)) up to
  // x_max = (5/4)^(2/5). The dashpot c x^(1/4) x' dissipates c * 2 int_0^x_max x^(1/4) x' dx along that
  // path, so to first order in c: 1 - e^2 = 4 c I with I = int_0^x_max x^(1/4) sqrt(1 - 4/5 x^(5/2)) dx.
  const double x_max = std::pow(1.25, 0.4);
  const double I =
      simpson([](double x) { return std::pow(x, 0.25) * std::sqrt(std::max(0.0, 1.0 - 0.8 * std::pow(x, 2.5))); }, 0.0,
              x_max, 200000);
  for (double c : {1e-3, 4e-3}) {
    const double predicted = 1.0 - 4.0 * c * I;  // e^2, first order
    const double e = hertzRestitution(c);
    std::printf("Hertz c = %.0e: e = %.6f, first-order energy balance %.6f\n", c, e, std::sqrt(predicted));
    EXPECT_NEAR(e * e, predicted, 10.0 * c * c) << "c " << c;  // the second-order remainder (about 4.4 c^2)
  }
  // The restitution falls with the damping, and the calibration inverts it.
  EXPECT_GT(hertzRestitution(0.1), hertzRestitution(0.5));
  for (double e : {0.9, 0.5, 0.2}) EXPECT_NEAR(hertzRestitution(hertzDampingCoefficient(e)), e, 1e-6);
  EXPECT_NEAR(hertzRestitution(0.0), 1.0, 1e-6);
}

TEST(ContactCalibration, HertzImpactMatchesTheClassicalFormulas) {
  const double E = effectiveYoungsModulus(1e8, 0.3, false), R = 0.005, m = 1e-3, v = 2.0;
  const HertzImpact h = hertzImpact(E, R, m, v);
  // Energy balance at the peak: m v^2 / 2 = 2/5 K d^(5/2).
  const double K = 4.0 / 3.0 * E * std::sqrt(R);
  EXPECT_NEAR(0.4 * K * std::pow(h.peak_overlap, 2.5), 0.5 * m * v * v, 1e-12 * m * v * v);
  EXPECT_NEAR(h.contact_time, 2.9432 * h.peak_overlap / v, 1e-4 * h.contact_time);
  EXPECT_NEAR(effectiveYoungsModulus(1e8, 0.3, true), 1e8 / 0.91, 1e-3);
}

TEST(ContactCalibration, RayleighTimeStepIsTheRadiusOverTheRayleighWaveSpeed) {
  // The Rayleigh-wave speed c_R = xi c_s solves (2 - xi^2)^2 = 4 sqrt(1 - xi^2) sqrt(1 - kappa xi^2),
  // kappa = c_s^2 / c_p^2 = (1 - 2 nu) / (2 (1 - nu)); the time step is pi R / c_R, and the code's
  // 0.1631 nu + 0.8766 is a fit to xi, good to a few tenths of a percent.
  const double R = 0.005, rho = 2500.0, E = 1e8;
  for (double nu : {0.0, 0.2, 0.3, 0.4, 0.49}) {
    const double kappa = (1.0 - 2.0 * nu) / (2.0 * (1.0 - nu));
    const double xi = bisection(
        [kappa](double x) {
          return std::pow(2.0 - x * x, 2) - 4.0 * std::sqrt(1.0 - x * x) * std::sqrt(1.0 - kappa * x * x);
        },
        0.5, 0.999);
    const double cs = std::sqrt(E / (2.0 * (1.0 + nu)) / rho);
    std::printf("nu %.2f: Rayleigh xi %.4f (fit %.4f)\n", nu, xi, 0.1631 * nu + 0.8766);
    EXPECT_NEAR(rayleighTimeStep(R, rho, E, nu) / (M_PI * R / (xi * cs)), 1.0, 0.005) << "nu " << nu;
  }
}
