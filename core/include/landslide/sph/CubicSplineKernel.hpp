#pragma once
#include "landslide/sph/SmoothingKernel.hpp"

namespace landslide {

// M4 cubic B-spline (Monaghan & Lattanzio 1985), support 2h; Bui et al. (2008) use it with h = 1.2 dx.
// value and derivative are inline: the SPH pair loops call them on this class directly, once a pair.
class CubicSplineKernel final : public SmoothingKernel {
 public:
  CubicSplineKernel(int dimension, double smoothing_length);
  std::string name() const override { return "cubic_spline"; }
  double supportFactor() const override { return 2.0; }
  double value(double r) const override {
    const double q = r / h_;
    if (q >= 2.0) return 0.0;
    if (q < 1.0) return norm_ * (1.0 - 1.5 * q * q + 0.75 * q * q * q);
    const double t = 2.0 - q;
    return norm_ * 0.25 * t * t * t;
  }
  double derivative(double r) const override {
    const double q = r / h_;
    if (q >= 2.0) return 0.0;
    if (q < 1.0) return norm_ * (-3.0 * q + 2.25 * q * q) / h_;
    const double t = 2.0 - q;
    return -norm_ * 0.75 * t * t / h_;
  }

 private:
  double norm_;
};

}  // namespace landslide
