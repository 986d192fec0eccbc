#include "landslide/sph/WendlandC2Kernel.hpp"

#include <cmath>

namespace landslide {

WendlandC2Kernel::WendlandC2Kernel(int dimension, double smoothing_length)
    : SmoothingKernel(dimension, smoothing_length) {
  const double h = smoothing_length;
  norm_ = dimension == 2 ? 7.0 / (4.0 * M_PI * h * h) : 21.0 / (16.0 * M_PI * h * h * h);
}

double WendlandC2Kernel::value(double r) const {
  const double q = r / h_;
  if (q >= 2.0) return 0.0;
  const double t = 1.0 - 0.5 * q;
  return norm_ * t * t * t * t * (2.0 * q + 1.0);
}

double WendlandC2Kernel::derivative(double r) const {
  const double q = r / h_;
  if (q >= 2.0) return 0.0;
  const double t = 1.0 - 0.5 * q;
  return -5.0 * norm_ * q * t * t * t / h_;
}

}  // namespace landslide
