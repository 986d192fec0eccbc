// Objectivity of the hypoelastic update with the Jaumann rate (paper eqs. 3-6): under a rigid rotation
// (velocity gradient L = W, no stretching) a stressed body's stress must turn with it,
// sigma(t) = R(t) sigma0 R(t)^T, with no stress made or lost; the explicit update is first order, so
// the error against that rotation halves when the step halves.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

#include "landslide/geomech/ConstitutiveModel.hpp"

using landslide::Mat3;

namespace {

// Turns sigma0 by a quarter turn about `axis` at angular speed omega in n explicit steps; returns the
// relative error against R sigma0 R^T.
double rotationError(const Mat3& sigma0, const Eigen::Vector3d& axis, int n) {
  const double omega = 2.0, T = 0.5 * M_PI / omega;  // rad/s; a quarter turn
  const double dt = T / n;
  const Eigen::Vector3d w = omega * axis.normalized();
  Mat3 L;  // v = w x r: L = [w]_x
  L << 0.0, -w.z(), w.y(), w.z(), 0.0, -w.x(), -w.y(), w.x(), 0.0;
  Mat3 s = sigma0;
  for (int k = 0; k < n; ++k) s = landslide::jaumannElasticPredictor(s, L, dt, 80e6, 133e6);
  const Mat3 R = Eigen::AngleAxisd(omega * T, axis.normalized()).toRotationMatrix();
  const Mat3 expected = R * sigma0 * R.transpose();
  return (s - expected).norm() / sigma0.norm();
}

Mat3 sampleStress() {
  Mat3 s;  // Pa: gravity-like compression with a shear, symmetric
  s << -120e3, 35e3, -8e3, 35e3, -60e3, 12e3, -8e3, 12e3, -90e3;
  return s;
}

}  // namespace

TEST(JaumannRate, StressTurnsWithARigidRotationAndConvergesAtFirstOrder) {
  for (const Eigen::Vector3d axis : {Eigen::Vector3d(0, 0, 1), Eigen::Vector3d(1, 2, -0.5)}) {
    const double e1 = rotationError(sampleStress(), axis, 2000);
    const double e2 = rotationError(sampleStress(), axis, 4000);
    // Explicit Euler on a rotation: an error of order (2 omega T)^2 / n, a few 1e-4 at n = 2000; a wrong
    // sign of the spin terms would turn the stress the other way (an error of order 1).
    EXPECT_LT(e1, 2e-3) << axis.transpose();
    EXPECT_NEAR(e1 / e2, 2.0, 0.1) << axis.transpose();
  }
}

TEST(JaumannRate, RigidRotationKeepsTheStressInvariants) {
  const Mat3 s0 = sampleStress();
  const double omega = 2.0, dt = 1e-5;
  Mat3 L = Mat3::Zero();
  L(0, 1) = -omega;
  L(1, 0) = omega;
  Mat3 s = s0;
  for (int k = 0; k < 20000; ++k) s = landslide::jaumannElasticPredictor(s, L, dt, 80e6, 133e6);
  // Mean stress exactly (the spin terms are traceless). J2 only grows by the explicit step's error: the
  // in-plane part of a tensor turns at twice the body's rate, and each Euler step of a rotation at rate
  // 2 omega stretches it by 1 + (2 omega dt)^2 in squared norm, so J2 grows by at most n (2 omega dt)^2
  // = 20000 * 1.6e-9 = 3.2e-5 (all of J2 in the plane of rotation; here part of it lies out of it).
  EXPECT_NEAR(s.trace(), s0.trace(), 1e-9 * std::abs(s0.trace()));
  auto j2 = [](const Mat3& m) {
    const Mat3 d = m - m.trace() / 3.0 * Mat3::Identity();
    return 0.5 * (d.array() * d.array()).sum();
  };
  const double growth = j2(s) / j2(s0) - 1.0;
  EXPECT_GT(growth, 0.0);
  EXPECT_LE(growth, 20000 * std::pow(2.0 * omega * dt, 2) * (1.0 + 1e-3));
  EXPECT_LT((s - s.transpose()).norm(), 1e-9 * s0.norm());  // stays symmetric
}
