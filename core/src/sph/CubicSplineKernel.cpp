#include "landslide/sph/CubicSplineKernel.hpp"

#include <cmath>

namespace landslide {

CubicSplineKernel::CubicSplineKernel(int dimension, double smoothing_length)
    : SmoothingKernel(dimension, smoothing_length) {
  const double h = smoothing_length;
  norm_ = dimension == 2 ? 10.0 / (7.0 * M_PI * h * h) : 1.0 / (M_PI * h * h * h);
}

double CubicSplineKernel::value(double r) const {
  const double q = r / h_;
  if (q >= 2.0) return 0.0;
  if (q < 1.0) return norm_ * (1.0 - 1.5 * q * q + 0.75 * q * q * q);
  const double t = 2.0 - q;
  return norm_ * 0.25 * t * t * t;
}

double CubicSplineKernel::derivative(double r) const {
  const double q = r / h_;
  if (q >= 2.0) return 0.0;
  if (q < 1.0) return norm_ * (-3.0 * q + 2.25 * q * q) / h_;
  const double t = 2.0 - q;
  return -norm_ * 0.75 * t * t / h_;
}

}  // namespace landslide
