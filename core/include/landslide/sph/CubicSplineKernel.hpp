#pragma once
#include "landslide/sph/SmoothingKernel.hpp"

namespace landslide {

// M4 cubic B-spline (Monaghan & Lattanzio 1985), support 2h; Bui et al. (2008) use it with h = 1.2 dx.
class CubicSplineKernel final : public SmoothingKernel {
 public:
  CubicSplineKernel(int dimension, double smoothing_length);
  std::string name() const override { return "cubic_spline"; }
  double supportFactor() const override { return 2.0; }
  double value(double r) const override;
  double derivative(double r) const override;

 private:
  double norm_;
};

}  // namespace landslide
