#pragma once
#include "landslide/sph/SmoothingKernel.hpp"

namespace landslide {

// Wendland C2 kernel, support 2h: W = a_d (1 - q/2)^4 (2q + 1). Resists pairing instability
// at the neighbour counts used for soil (SPHinXsys uses it with h = 1.3 dx).
// value and derivative are inline: the SPH pair loops call them on this class directly, once a pair.
class WendlandC2Kernel final : public SmoothingKernel {
 public:
  WendlandC2Kernel(int dimension, double smoothing_length);
  std::string name() const override { return "wendland_c2"; }
  double supportFactor() const override { return 2.0; }
  double value(double r) const override {
    const double q = r / h_;
    if (q >= 2.0) return 0.0;
    const double t = 1.0 - 0.5 * q;
    return norm_ * t * t * t * t * (2.0 * q + 1.0);
  }
  double derivative(double r) const override {
    const double q = r / h_;
    if (q >= 2.0) return 0.0;
    const double t = 1.0 - 0.5 * q;
    return -5.0 * norm_ * q * t * t * t / h_;
  }
  // -5 a_d q t^3 / (h r) with q / r = 1 / h: no division in the pair loops (three divisions there were
  // about 40% of the momentum loop's samples).
  double derivativeOverR(double r) const override {
    if (r >= support_) return 0.0;
    const double t = 1.0 - half_inv_h_ * r;
    return gradient_norm_ * t * t * t;
  }

 private:
  double norm_;           // a_d / h^d
  double gradient_norm_;  // -5 a_d / h^(d+2)
  double half_inv_h_;     // 1 / (2h)
  double support_;        // 2h
};

}  // namespace landslide
