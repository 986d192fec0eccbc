#include "landslide/sph/SmoothingKernel.hpp"

#include <stdexcept>

#include "landslide/sph/CubicSplineKernel.hpp"
#include "landslide/sph/WendlandC2Kernel.hpp"

namespace landslide {

SmoothingKernel::SmoothingKernel(int dimension, double smoothing_length)
    : dimension_(dimension), h_(smoothing_length) {
  if (dimension != 2 && dimension != 3) throw std::invalid_argument("kernel dimension must be 2 or 3");
  if (!(smoothing_length > 0.0)) throw std::invalid_argument("smoothing length must be positive");
}

std::vector<std::string> kernelStyles() { return {"wendland_c2", "cubic_spline"}; }

std::unique_ptr<SmoothingKernel> makeKernel(const std::string& name, int dimension, double smoothing_length) {
  if (name == "wendland_c2") return std::make_unique<WendlandC2Kernel>(dimension, smoothing_length);
  if (name == "cubic_spline") return std::make_unique<CubicSplineKernel>(dimension, smoothing_length);
  throw std::invalid_argument("unknown kernel '" + name + "' (allowed: wendland_c2, cubic_spline)");
}

}  // namespace landslide
