// Super-quadric shapes against closed forms (sphere, ellipsoid, the box limit) and against an
// independent lattice integration for a blocky shape.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <random>

#include "landslide/dem/ContactGeometry.hpp"
#include "landslide/dem/CubeRoot.hpp"
#include "landslide/dem/SuperQuadric.hpp"

using namespace landslide;
using namespace landslide::dem;

TEST(SuperQuadric, SphereVolumeAndInertiaMatchClosedForms) {
  const SuperQuadric s = SuperQuadric::sphere(0.3);
  EXPECT_TRUE(s.isSphere());
  EXPECT_NEAR(s.volume(), 4.0 / 3.0 * M_PI * 0.027, 1e-12);
  EXPECT_NEAR(s.inertiaPerMass().x(), 0.4 * 0.09, 1e-12);
  EXPECT_NEAR(s.boundingRadius(), 0.3, 1e-15);
}

TEST(SuperQuadric, EllipsoidVolumeAndInertiaMatchClosedForms) {
  const SuperQuadric e(Vec3(0.3, 0.2, 0.1), 2.0);
  EXPECT_FALSE(e.isSphere());
  EXPECT_NEAR(e.volume(), 4.0 / 3.0 * M_PI * 0.006, 1e-12);
  const Vec3 I = e.inertiaPerMass();
  EXPECT_NEAR(I.x(), (0.04 + 0.01) / 5.0, 1e-12);
  EXPECT_NEAR(I.y(), (0.09 + 0.01) / 5.0, 1e-12);
  EXPECT_NEAR(I.z(), (0.09 + 0.04) / 5.0, 1e-12);
  EXPECT_NEAR(e.boundingRadius(), 0.3, 0.3 * 2e-3);
}

TEST(SuperQuadric, BlockyShapesTendToTheBox) {
  const Vec3 a(0.3, 0.2, 0.1);
  double previous = 1.0;
  for (double n : {4.0, 10.0, 30.0, 100.0}) {
    const SuperQuadric s(a, n);
    const double box_volume = 8.0 * a.prod();
    const double gap = 1.0 - s.volume() / box_volume;
    EXPECT_GT(gap, 0.0);
    EXPECT_LT(gap, previous);  // monotone approach
    previous = gap;
    const Vec3 I = s.inertiaPerMass();
    EXPECT_LT(std::abs(I.x() / ((0.04 + 0.01) / 3.0) - 1.0), n >= 100 ? 0.03 : 1.0);
  }
  EXPECT_LT(previous, 0.02);  // n = 100 within 2% of the box
  // The corner of a cube-like body: |x| = a 3^(-1/n) on each axis, bounding radius sqrt(3) a 3^(-1/n).
  const SuperQuadric cube(Vec3::Constant(0.1), 8.0);
  EXPECT_NEAR(cube.boundingRadius(), std::sqrt(3.0) * 0.1 * std::pow(3.0, -1.0 / 8.0), 2e-3 * 0.1);
}

TEST(SuperQuadric, VolumeAndSecondMomentsAgreeWithLatticeIntegration) {
  const Vec3 a(0.3, 0.2, 0.15);
  const SuperQuadric s(a, 4.0);
  const int m = 160;  // cells per axis
  double volume = 0.0, xx = 0.0;
  const Vec3 h = 2.0 * a / m;
  for (int i = 0; i < m; ++i)
    for (int j = 0; j < m; ++j)
      for (int k = 0; k < m; ++k) {
        const Vec3 x(-a.x() + (i + 0.5) * h.x(), -a.y() + (j + 0.5) * h.y(), -a.z() + (k + 0.5) * h.z());
        if (s.insideOutside(x) < 1.0) {
          volume += h.prod();
          xx += h.prod() * (x.y() * x.y() + x.z() * x.z());
        }
      }
  EXPECT_NEAR(s.volume() / volume, 1.0, 2e-3);
  EXPECT_NEAR(s.inertiaPerMass().x() / (xx / volume), 1.0, 3e-3);
}

TEST(SuperQuadric, SupportPointsLieOnTheSurfaceWithTheirNormalAlongTheDirection) {
  std::mt19937 rng(7);
  std::normal_distribution<double> g;
  for (double n : {2.0, 3.0, 6.0, 12.0}) {
    const SuperQuadric s(Vec3(0.3, 0.2, 0.12), n);
    for (int k = 0; k < 200; ++k) {
      const Vec3 d = Vec3(g(rng), g(rng), g(rng)).normalized();
      const Vec3 x = s.support(d);
      EXPECT_NEAR(s.insideOutside(x), 1.0, 1e-9);
      EXPECT_GT(s.normalAt(x).dot(d), 1.0 - 1e-9);
      EXPECT_LE(x.norm(), s.boundingRadius());
    }
  }
}

TEST(SuperQuadric, SupportJacobianAgreesWithCentralDifferencesAndAnnihilatesTheDirection) {
  std::mt19937 rng(11);
  std::normal_distribution<double> g;
  for (double n : {2.0, 3.0, 4.0, 6.0, 12.0}) {
    for (const SuperQuadric& s : {SuperQuadric(Vec3(0.3, 0.2, 0.12), n), SuperQuadric::sphere(0.2)}) {
      for (int k = 0; k < 100; ++k) {
        const Vec3 d = Vec3(g(rng), g(rng), g(rng)).normalized();
        Mat3 j;
        const Vec3 x = s.support(d, j);
        EXPECT_LT((x - s.support(d)).norm(), 1e-15);
        // Central differences: an error of order h^2 times the third derivative, which grows as a
        // component of d goes to zero (like |d_i|^(1/(n-1) - 3)): the step is taken relative to it.
        const double h = 1e-4 * std::min(1.0, d.cwiseAbs().minCoeff());
        Mat3 fd;
        for (int c = 0; c < 3; ++c)
          fd.col(c) = (s.support(d + h * Vec3::Unit(c)) - s.support(d - h * Vec3::Unit(c))) / (2 * h);
        EXPECT_LT((j - fd).norm(), 1e-5 * (1.0 + fd.norm())) << "n " << n << " d " << d.transpose();
        EXPECT_LT((j * d).norm(), 1e-12 * (1.0 + j.norm()));  // degree zero in d
      }
    }
  }
}

TEST(SuperQuadric, RestingHeightOnFaceAndCornerFromThePlaneContact) {
  // A cube-like body (n = 8) over the plane y = 0: the overlap vanishes when the centre is at the
  // support value along -y, a on a face and sqrt(3) a 3^(-1/n) balanced on a corner.
  const double a = 0.05, n = 8.0;
  const SuperQuadric cube(Vec3::Constant(a), n);
  auto height = [&](const Mat3& R) {
    const BodyPose pose{&cube, Vec3::Zero(), R};
    return -supportWorld(pose, -Vec3::UnitY()).y();
  };
  EXPECT_NEAR(height(Mat3::Identity()), a, 1e-12);
  // Rotate the body diagonal (1,1,1)/sqrt3 onto -y.
  const Mat3 corner = Eigen::Quaterniond::FromTwoVectors(Vec3(1, 1, 1).normalized(), -Vec3::UnitY()).toRotationMatrix();
  EXPECT_NEAR(height(corner), std::sqrt(3.0) * a * std::pow(3.0, -1.0 / n), 1e-9);
  const BodyPose resting{&cube, Vec3(0, 0.999 * a, 0), Mat3::Identity()};
  const auto c = planeContact(resting, Vec3::Zero(), Vec3::UnitY());
  ASSERT_TRUE(c.has_value());
  EXPECT_NEAR(c->overlap, 0.001 * a, 1e-12);
}

// The n = 4 support function's cube root: y^3 = x to rounding (the reference is the definition, not
// libm) over the whole range of normal doubles, perfect cubes to an ulp, and libm's answer where it
// hands over (zero, subnormals, negatives).
TEST(SuperQuadric, CubeRootCubesBackToItsArgumentToRounding) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> exponent(-307.0, 307.0), unit(0.0, 1.0);
  double worst = 0.0;
  for (int i = 0; i < 200000; ++i) {
    const double x = i % 2 ? std::pow(10.0, exponent(rng)) : unit(rng) + 1e-300;
    const double y = cubeRoot(x);
    // y carries a relative error e, y^3 carries 3e (plus the cubing's rounding).
    worst = std::max(worst, std::abs(y * y * y - x) / x / 3.0);
  }
  EXPECT_LT(worst, 4.0 * std::ldexp(1.0, -52));
  for (double c : {1.0, 2.0, 3.0, 10.0, 0.5})
    EXPECT_NEAR(cubeRoot(c * c * c), c, 2.0 * std::ldexp(c, -52));
  EXPECT_LE(std::abs(cubeRoot(0.0)), 1e-300);
  EXPECT_NEAR(cubeRoot(-8.0), -2.0, 1e-15);
  EXPECT_NEAR(cubeRoot(1e-310), std::cbrt(1e-310), 1e-120);
}
