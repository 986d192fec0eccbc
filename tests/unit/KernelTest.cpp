// Kernel normalisation and gradient consistency on regular lattices, 2D and 3D, for every kernel style.
#include <gtest/gtest.h>

#include <cmath>

#include "landslide/sph/SmoothingKernel.hpp"

using namespace landslide;

namespace {

struct Case {
  std::string kernel;
  int dim;
  friend void PrintTo(const Case& c, std::ostream* os) { *os << c.kernel << " " << c.dim << "D"; }
};

class KernelTest : public ::testing::TestWithParam<Case> {};

// Sums over a lattice of spacing dx around a particle displaced from a lattice site, so the check is
// not a symmetric special case. The lattice is fine (h = 4 dx) so that the sums approximate the
// continuous integrals: int W dV = 1 and int (x' - x) (x) grad W dV = I. At the solver's h = 1.3 dx
// the lattice sums are off by about 2%, which is why the solver corrects its velocity gradient.
constexpr double kRatio = 4.0;
template <class F>
void forLattice(int dim, double dx, double reach, F&& f) {
  const int n = static_cast<int>(std::ceil(reach / dx)) + 1;
  for (int i = -n; i <= n; ++i)
    for (int j = -n; j <= n; ++j)
      for (int k = (dim == 3 ? -n : 0); k <= (dim == 3 ? n : 0); ++k) f(Vec3(i * dx, j * dx, k * dx));
}

TEST_P(KernelTest, IntegratesToOne) {
  const auto [name, dim] = GetParam();
  const double dx = 0.1;
  auto W = makeKernel(name, dim, kRatio * dx);
  const double V = std::pow(dx, dim);
  const Vec3 xa(0.013, -0.021, dim == 3 ? 0.007 : 0.0);
  double sum = 0.0;
  forLattice(dim, dx, W->supportRadius(), [&](const Vec3& xb) { sum += V * W->value((xa - xb).norm()); });
  EXPECT_NEAR(sum, 1.0, 1e-3) << name << " " << dim << "D";
}

TEST_P(KernelTest, GradientOfLinearFieldIsExact) {
  // sum V_b (x_b - x_a) (x) grad_a W_ab = I on a full lattice (first-order consistency).
  const auto [name, dim] = GetParam();
  const double dx = 0.1;
  auto W = makeKernel(name, dim, kRatio * dx);
  const double V = std::pow(dx, dim);
  const Vec3 xa(0.013, -0.021, dim == 3 ? 0.007 : 0.0);
  Mat3 B = Mat3::Zero();
  forLattice(dim, dx, W->supportRadius(), [&](const Vec3& xb) {
    const Vec3 r = xa - xb;
    B += V * (xb - xa) * W->gradient(r, r.norm()).transpose();
  });
  for (int i = 0; i < dim; ++i)
    for (int j = 0; j < dim; ++j) EXPECT_NEAR(B(i, j), i == j ? 1.0 : 0.0, 1e-3) << name << " " << i << j;
}

TEST_P(KernelTest, DerivativeMatchesFiniteDifference) {
  const auto [name, dim] = GetParam();
  auto W = makeKernel(name, dim, 0.5);
  for (double r = 0.05; r < W->supportRadius(); r += 0.0731) {
    const double e = 1e-6;
    const double fd = (W->value(r + e) - W->value(r - e)) / (2 * e);
    EXPECT_NEAR(W->derivative(r), fd, 1e-6 * std::max(1.0, std::abs(fd))) << name << " r=" << r;
  }
  EXPECT_DOUBLE_EQ(W->value(W->supportRadius() * 1.0001), 0.0);
}

// The pair loops use (dW/dr) / r, which a kernel may write without the division: it must be the
// finite-difference derivative over r too, and vanish beyond the support.
TEST_P(KernelTest, DerivativeOverRMatchesFiniteDifference) {
  const auto [name, dim] = GetParam();
  auto W = makeKernel(name, dim, 0.5);
  for (double r = 0.05; r < W->supportRadius(); r += 0.0731) {
    const double e = 1e-6;
    const double fd = (W->value(r + e) - W->value(r - e)) / (2 * e) / r;
    EXPECT_NEAR(W->derivativeOverR(r), fd, 1e-6 * std::max(1.0, std::abs(fd))) << name << " r=" << r;
  }
  EXPECT_NEAR(W->derivativeOverR(W->supportRadius() * 1.0001), 0.0, 1e-300);
}

INSTANTIATE_TEST_SUITE_P(AllStyles, KernelTest,
                         ::testing::Values(Case{"wendland_c2", 2}, Case{"wendland_c2", 3}, Case{"cubic_spline", 2},
                                           Case{"cubic_spline", 3}),
                         [](const auto& info) { return info.param.kernel + "_" + std::to_string(info.param.dim) + "d"; });

TEST(KernelFactory, UnknownStyleNamesAllowedOnes) {
  try {
    makeKernel("gaussian", 2, 1.0);
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("wendland_c2"), std::string::npos);
  }
}

}  // namespace
