#include "landslide/sph/CubicSplineKernel.hpp"

#include <cmath>

namespace landslide {

CubicSplineKernel::CubicSplineKernel(int dimension, double smoothing_length)
    : SmoothingKernel(dimension, smoothing_length) {
  const double h = smoothing_length;
  norm_ = dimension == 2 ? 10.0 / (7.0 * M_PI * h * h) : 1.0 / (M_PI * h * h * h);
}

}  // namespace landslide
