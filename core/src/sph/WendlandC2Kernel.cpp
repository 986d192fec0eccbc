#include "landslide/sph/WendlandC2Kernel.hpp"

#include <cmath>

namespace landslide {

WendlandC2Kernel::WendlandC2Kernel(int dimension, double smoothing_length)
    : SmoothingKernel(dimension, smoothing_length) {
  const double h = smoothing_length;
  norm_ = dimension == 2 ? 7.0 / (4.0 * M_PI * h * h) : 21.0 / (16.0 * M_PI * h * h * h);
  gradient_norm_ = -5.0 * norm_ / (h * h);
  half_inv_h_ = 0.5 / h;
  support_ = 2.0 * h;
}

}  // namespace landslide
