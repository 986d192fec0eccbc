#pragma once
#include "landslide/sph/SmoothingKernel.hpp"

namespace landslide {

// Wendland C2 kernel, support 2h: W = a_d (1 - q/2)^4 (2q + 1). Resists pairing instability
// at the neighbour counts used for soil (SPHinXsys uses it with h = 1.3 dx).
class WendlandC2Kernel final : public SmoothingKernel {
 public:
  WendlandC2Kernel(int dimension, double smoothing_length);
  std::string name() const override { return "wendland_c2"; }
  double supportFactor() const override { return 2.0; }
  double value(double r) const override;
  double derivative(double r) const override;

 private:
  double norm_;  // a_d / h^d
};

}  // namespace landslide
