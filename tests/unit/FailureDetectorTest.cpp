// The failure detector on its own, fed synthetic V(t) (mass-weighted mean speed) and d(t) (mean
// displacement since the cohesion drop) with known answers (paper, "Failure detection and slip
// surface estimation"): the critical point is where dV/dt ~ 0; failed when d/H then exceeds the
// threshold; stable at a critical point where d/H stays below it -- with failure.projection_time 0
// the paper's rule as written, with a projection our guard against the speed peak of a slow slide.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>

#include "landslide/geomech/FailureDetector.hpp"

using landslide::FailureDetector;
using landslide::FailureSettings;

namespace {

constexpr double kDt = 0.01;  // s between samples, as a history of the SPH run gives them

FailureSettings settings(double projection_time, double window = 0.2, double min_time = 0.2) {
  FailureSettings s;
  s.displacement_threshold = 0.001;
  s.acceleration_tolerance = 0.005;
  s.min_time = min_time;
  s.window = window;
  s.slope_height = 10.0;  // threshold: d = 0.01 m
  s.projection_time = projection_time;
  return s;
}

// Samples V and d every kDt from t = 0 until the detector decides or t_end; returns the detector.
FailureDetector feed(const FailureSettings& s, const std::function<double(double)>& v,
                     const std::function<double(double)>& d, double t_end) {
  FailureDetector det(s);
  det.start(0.0);
  for (int k = 0; k * kDt <= t_end + 1e-12; ++k) {
    const double t = k * kDt;
    if (det.sample(t, v(t), d(t))) break;
  }
  return det;
}

// A slow slide that peaks: V rises at 0.015 m/s^2 to 0.015 m/s at t = 1 s and falls back at the same
// rate; d = integral of V: 0.0075 m at the peak, and d = 0.01 m (the threshold) at t = 1 + (1 - sqrt(2/3))
// = 1.1835 s.
double slideSpeed(double t) { return t <= 1.0 ? 0.015 * t : std::max(0.0, 0.015 * (2.0 - t)); }
double slideDisplacement(double t) {
  if (t <= 1.0) return 0.0075 * t * t;
  const double s = std::min(t, 2.0) - 1.0;
  return 0.0075 + 0.015 * s - 0.0075 * s * s;
}

}  // namespace

TEST(FailureDetector, PapersRuleDecidesStableAtTheSpeedPeakOfASlowSlide) {
  // projection_time 0: at the critical point (the window centred on the peak, t ~ 1.1 s) d/H is
  // 0.00089 < 0.001: stable, as the paper's rule says.
  const FailureDetector det = feed(settings(0.0), slideSpeed, slideDisplacement, 3.0);
  const auto& r = det.decision();
  ASSERT_TRUE(r.decided);
  EXPECT_FALSE(r.failed);
  EXPECT_EQ(r.reason, "critical_point");
  EXPECT_GT(r.time, 1.0);
  EXPECT_LT(r.time, 1.2);
  EXPECT_LT(std::abs(r.mean_acceleration), 0.005);
  EXPECT_NEAR(r.normalised_displacement, slideDisplacement(r.time) / 10.0, 1e-12);
}

TEST(FailureDetector, ProjectionSeesThePeakIsNoRestAndDecidesFailedWhenDCrossesTheThreshold) {
  // projection_time 1 s: at the peak d + V * 1 s = 0.023 m > 0.01 m, not stable; the critical point
  // has been seen, so the first sample past d = 0.01 m (t = 1.1835 s) decides "failed".
  const FailureDetector det = feed(settings(1.0), slideSpeed, slideDisplacement, 3.0);
  const auto& r = det.decision();
  ASSERT_TRUE(r.decided);
  EXPECT_TRUE(r.failed);
  EXPECT_EQ(r.reason, "critical_point");
  EXPECT_GE(r.time, 1.0 + (1.0 - std::sqrt(2.0 / 3.0)));
  EXPECT_LE(r.time, 1.0 + (1.0 - std::sqrt(2.0 / 3.0)) + kDt + 1e-12);
  EXPECT_GT(r.normalised_displacement, 0.001);
}

TEST(FailureDetector, SlideAtConstantSpeedFailsOnceItsAccelerationVanishes) {
  // V = 0.05 t to t = 1 s, then 0.05 m/s: dV/dt (least squares over the window) falls below the
  // tolerance only once the window is (nearly) all plateau, t in (1.1, 1.2] s; d/H is then far above
  // the threshold: failed, with d(t) = 0.025 + 0.05 (t - 1) at the decision.
  auto v = [](double t) { return 0.05 * std::min(t, 1.0); };
  auto d = [](double t) { return t <= 1.0 ? 0.025 * t * t : 0.025 + 0.05 * (t - 1.0); };
  const FailureDetector det = feed(settings(1.0), v, d, 3.0);
  const auto& r = det.decision();
  ASSERT_TRUE(r.decided);
  EXPECT_TRUE(r.failed);
  EXPECT_EQ(r.reason, "critical_point");
  EXPECT_GT(r.time, 1.1);
  EXPECT_LE(r.time, 1.2 + 1e-12);
  EXPECT_NEAR(r.normalised_displacement, d(r.time) / 10.0, 1e-12);
}

TEST(FailureDetector, ElasticSettlingIsStableAtItsCriticalPoint) {
  // V decays as 0.05 exp(-t / 0.1) (the slope settling after the drop), d -> 0.005 m (d/H = 0.0005):
  // stable at the first critical point after min_time, with either rule.
  auto v = [](double t) { return 0.05 * std::exp(-t / 0.1); };
  auto d = [](double t) { return 0.005 * (1.0 - std::exp(-t / 0.1)); };
  for (const double projection : {0.0, 1.0}) {
    const FailureDetector det = feed(settings(projection, 0.5, 0.5), v, d, 5.0);
    const auto& r = det.decision();
    ASSERT_TRUE(r.decided) << projection;
    EXPECT_FALSE(r.failed) << projection;
    EXPECT_EQ(r.reason, "critical_point");
    EXPECT_LT(r.time, 1.5) << projection;
    EXPECT_LT(std::abs(r.mean_acceleration), 0.005);
  }
}

TEST(FailureDetector, NoCriticalPointLeavesTheDecisionToTheEndTime) {
  // Steady acceleration 0.05 m/s^2 > tolerance: sample() never decides; at time.end the displacement
  // decides (d = 0.025 t^2: 0.1 m at 2 s, failed) -- and below the threshold it is stable.
  auto v = [](double t) { return 0.05 * t; };
  auto d = [](double t) { return 0.025 * t * t; };
  FailureDetector det = feed(settings(1.0), v, d, 2.0);
  EXPECT_FALSE(det.decision().decided);
  det.decideNow(2.0, d(2.0));
  EXPECT_TRUE(det.decision().decided);
  EXPECT_TRUE(det.decision().failed);
  EXPECT_EQ(det.decision().reason, "end_time");
  EXPECT_NEAR(det.decision().normalised_displacement, 0.01, 1e-12);

  FailureDetector quiet = feed(settings(1.0), v, [](double t) { return 1e-4 * t; }, 2.0);
  EXPECT_FALSE(quiet.decision().decided);
  quiet.decideNow(2.0, 2e-4);
  EXPECT_FALSE(quiet.decision().failed);
  EXPECT_EQ(quiet.decision().reason, "end_time");
}

TEST(FailureDetector, NothingIsDecidedBeforeMinTime) {
  // A slope already still (V = 0, d = 0) at the drop: the critical point holds from the first full
  // window, but no decision comes before min_time.
  const FailureDetector det = feed(settings(1.0, 0.2, 0.8), [](double) { return 0.0; }, [](double) { return 0.0; }, 3.0);
  ASSERT_TRUE(det.decision().decided);
  EXPECT_FALSE(det.decision().failed);
  EXPECT_GE(det.decision().time, 0.8 - 1e-12);
  EXPECT_LT(det.decision().time, 0.8 + kDt + 1e-12);
}
