// The artificial stress's weight f^n, f = W(r) / W(dx), tabulated over the kernel's support, against
// pow itself at points between the table's nodes, for every kernel, plane strain and 3D, the default
// exponent and Monaghan's n = 4.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "landslide/sph/ArtificialStressFactor.hpp"

using namespace landslide;

TEST(ArtificialStressFactor, TableIsPowWithinOneInATrillionOverTheSupport) {
  const double spacing = 0.5, h = 1.3 * spacing;  // the solver's h = 1.3 dx
  for (const std::string& name : kernelStyles())
    for (const int dim : {2, 3})
      for (const double n : {2.55, 4.0}) {
        const auto kernel = makeKernel(name, dim, h);
        const ArtificialStressFactor factor(*kernel, spacing, n);
        const double top = factor.exact(0.0), support = kernel->supportRadius();
        double worst = 0.0;
        // 100,003 points: off the nodes, so the pieces' interiors are what is measured.
        for (int k = 0; k <= 100003; ++k) {
          const double r = support * k / 100003.0;
          worst = std::max(worst, std::abs(factor(r) - factor.exact(r)));
        }
        std::printf("%s %dD n = %.2f: f(0)^n = %.4g, worst |table - pow| %.2g\n", name.c_str(), dim, n, top, worst);
        EXPECT_LT(worst, 1e-12 * top) << name << " " << dim << "D n = " << n;
        EXPECT_NEAR(factor(spacing), 1.0, 1e-12);  // f(dx) = 1 by its definition
        EXPECT_NEAR(factor(support), 0.0, 1e-300);
        EXPECT_NEAR(factor(2.0 * support), 0.0, 1e-300);
      }
}
