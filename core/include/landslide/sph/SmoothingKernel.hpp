#pragma once
// SPH smoothing kernel interface. Kernels are selected by name (makeKernel), like LAMMPS styles.
#include <memory>
#include <string>
#include <vector>

#include "landslide/Types.hpp"

namespace landslide {

class SmoothingKernel {
 public:
  SmoothingKernel(int dimension, double smoothing_length);
  virtual ~SmoothingKernel() = default;

  int dimension() const { return dimension_; }
  double smoothingLength() const { return h_; }
  // Radius beyond which W vanishes.
  double supportRadius() const { return supportFactor() * h_; }

  virtual std::string name() const = 0;
  virtual double supportFactor() const = 0;
  virtual double value(double r) const = 0;       // W(r)
  virtual double derivative(double r) const = 0;  // dW/dr
  // (dW/dr) / r, the factor of r_ab in grad W: a kernel may write it without dividing by r.
  virtual double derivativeOverR(double r) const { return derivative(r) / r; }

  // Gradient with respect to x_a of W(|x_a - x_b|), given r_ab = x_a - x_b and r = |r_ab|.
  Vec3 gradient(const Vec3& r_ab, double r) const { return gradientOf(*this, r_ab, r); }
  // The same gradient on a kernel's own class K: where K is final, its derivative is called (and
  // inlined) without the vtable, as the SPH pair loops do.
  // V is the separation's vector type (the plane-strain loops pass the x-y block alone).
  template <class K, class V>
  static V gradientOf(const K& kernel, const V& r_ab, double r) {
    return V(gradientWeightOf(kernel, r) * r_ab);
  }
  // The gradient's factor w in grad W = w r_ab: (dW/dr) / r, and zero for coincident particles (r below
  // 1e-12 h), whose separation has no direction. For pair loops that keep w and rebuild grad W from r_ab.
  template <class K>
  static double gradientWeightOf(const K& kernel, double r) {
    return r > 1e-12 * kernel.smoothingLength() ? kernel.derivativeOverR(r) : 0.0;
  }

 protected:
  int dimension_;
  double h_;
};

// Creates a kernel by style name; throws std::invalid_argument naming the allowed styles.
std::unique_ptr<SmoothingKernel> makeKernel(const std::string& name, int dimension, double smoothing_length);
// Style names makeKernel accepts.
std::vector<std::string> kernelStyles();

}  // namespace landslide
