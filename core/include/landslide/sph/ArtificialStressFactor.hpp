#pragma once
// The artificial stress's weight f^n of a pair at distance r, f = W(r) / W(dx) (Gray, Monaghan & Swift
// 2001; the tensile correction of the paper's eq. 2), as a table over the kernel's support: a cubic
// Hermite piece per interval, from f^n and its derivative at the interval's ends. Within 1e-12 of
// W(dx)-normalised pow over the support (tested), for a few multiplies where libm's pow was 9% of the
// 3D slice's step.
#include <cstddef>
#include <vector>

#include "landslide/sph/SmoothingKernel.hpp"

namespace landslide {

class ArtificialStressFactor {
 public:
  ArtificialStressFactor(const SmoothingKernel& kernel, double spacing, double exponent, std::size_t intervals = 4096);
  // f(r)^n; zero at and beyond the support, where W is.
  double operator()(double r) const {
    const double x = r * inverse_step_;
    if (!(x < static_cast<double>(intervals_))) return 0.0;
    const std::size_t i = static_cast<std::size_t>(x);
    const double t = x - static_cast<double>(i);
    const double* c = &coefficients_[4 * i];
    return c[0] + t * (c[1] + t * (c[2] + t * c[3]));
  }
  // The exact value, pow(W(r) / W(dx), n): what the table stands for.
  double exact(double r) const;

 private:
  const SmoothingKernel& kernel_;
  double w_spacing_, exponent_, inverse_step_;
  std::size_t intervals_;
  std::vector<double> coefficients_;  // per interval: c0 + t (c1 + t (c2 + t c3)), t in [0, 1)
};

}  // namespace landslide
