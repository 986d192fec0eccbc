#include "landslide/sph/ArtificialStressFactor.hpp"

#include <cmath>

namespace landslide {

ArtificialStressFactor::ArtificialStressFactor(const SmoothingKernel& kernel, double spacing, double exponent,
                                               std::size_t intervals)
    : kernel_(kernel),
      w_spacing_(kernel.value(spacing)),
      exponent_(exponent),
      inverse_step_(static_cast<double>(intervals) / kernel.supportRadius()),
      intervals_(intervals),
      coefficients_(4 * intervals) {
  const double step = kernel.supportRadius() / static_cast<double>(intervals);
  // d(f^n)/dr = n f^(n-1) W'(r) / W(dx), times the step for the piece's t in [0, 1].
  auto slope = [&](double r) {
    const double f = kernel.value(r) / w_spacing_;
    return f > 0.0 ? exponent_ * std::pow(f, exponent_ - 1.0) * kernel.derivative(r) / w_spacing_ * step : 0.0;
  };
  for (std::size_t i = 0; i < intervals; ++i) {
    const double r0 = step * static_cast<double>(i), r1 = step * static_cast<double>(i + 1);
    const double y0 = exact(r0), y1 = i + 1 == intervals ? 0.0 : exact(r1);
    const double m0 = slope(r0), m1 = i + 1 == intervals ? 0.0 : slope(r1);
    double* c = &coefficients_[4 * i];
    c[0] = y0;
    c[1] = m0;
    c[2] = 3.0 * (y1 - y0) - 2.0 * m0 - m1;
    c[3] = 2.0 * (y0 - y1) + m0 + m1;
  }
}

double ArtificialStressFactor::exact(double r) const { return std::pow(kernel_.value(r) / w_spacing_, exponent_); }

}  // namespace landslide
