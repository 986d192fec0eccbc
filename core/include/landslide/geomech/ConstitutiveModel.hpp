#pragma once
// Stress update of one particle over one step, selected by name (makeConstitutiveModel).
// Materials are separate from particle dynamics: a model sees one stress, one velocity gradient.
#include <memory>
#include <string>
#include <vector>

#include "landslide/geomech/Material.hpp"
#include "landslide/Types.hpp"

namespace landslide {

// Plastic strain produced by one update.
struct PlasticIncrement {
  double shear = 0.0;       // equivalent plastic shear strain increment (engineering, = delta lambda)
  double von_mises = 0.0;   // von Mises equivalent increment sqrt(2/3 de_p:de_p)
};

class ConstitutiveModel {
 public:
  explicit ConstitutiveModel(const MaterialParameters& m) : material_(m) {}
  virtual ~ConstitutiveModel() = default;
  virtual std::string name() const = 0;

  // Advances `stress` over dt under the velocity gradient L (L_ij = dv_i/dx_j); the particle has
  // already accumulated `plastic_strain`. Returns the plastic increment of this step.
  virtual PlasticIncrement update(Mat3& stress, const Mat3& L, double dt, double plastic_strain) const = 0;

  // Two-stage loading changes the cohesion between stages.
  virtual void setCohesion(double cohesion) { material_.cohesion = cohesion; }
  const MaterialParameters& material() const { return material_; }

 protected:
  MaterialParameters material_;
};

// Elastic predictor of the hypoelastic law with the Jaumann rate (eqs. 3-6):
// sigma + dt (2G D' + K tr(D) I + Omega sigma - sigma Omega).
// Inline: the models call it once a particle a step, and the call returned the 3 x 3 through memory.
inline Mat3 jaumannElasticPredictor(const Mat3& stress, const Mat3& L, double dt, double G, double K) {
  // Written out on the six independent components: the stress is symmetric and so is the rate, and the
  // 3 x 3 expression (D, Omega, D', two products, as Eigen temporaries) was a sixth of a plane-strain step.
  // D = (L + L^T) / 2, Omega = (L - L^T) / 2 (w01 = Omega_01, ...), symmetric stress s.
  const double w01 = 0.5 * (L(0, 1) - L(1, 0)), w02 = 0.5 * (L(0, 2) - L(2, 0)), w12 = 0.5 * (L(1, 2) - L(2, 1));
  const double trD = L(0, 0) + L(1, 1) + L(2, 2);
  const double s00 = stress(0, 0), s11 = stress(1, 1), s22 = stress(2, 2);
  const double s01 = stress(0, 1), s02 = stress(0, 2), s12 = stress(1, 2);
  // M = Omega s; the spin term of eq. 6 is Omega s - s Omega = M + M^T (s symmetric, Omega antisymmetric).
  const double m00 = w01 * s01 + w02 * s02, m11 = -w01 * s01 + w12 * s12, m22 = -w02 * s02 - w12 * s12;
  const double m01 = w01 * s11 + w02 * s12, m10 = -w01 * s00 + w12 * s02;
  const double m02 = w01 * s12 + w02 * s22, m20 = -w02 * s00 - w12 * s01;
  const double m12 = -w01 * s02 + w12 * s22, m21 = -w02 * s01 - w12 * s11;
  // eq. 6: 2G D' + K tr(D) I on the diagonal, 2G D off it.
  const double volumetric = (K - 2.0 * G / 3.0) * trD, two_g = 2.0 * G;
  Mat3 out;
  out(0, 0) = s00 + dt * (two_g * L(0, 0) + volumetric + 2.0 * m00);
  out(1, 1) = s11 + dt * (two_g * L(1, 1) + volumetric + 2.0 * m11);
  out(2, 2) = s22 + dt * (two_g * L(2, 2) + volumetric + 2.0 * m22);
  out(0, 1) = out(1, 0) = s01 + dt * (G * (L(0, 1) + L(1, 0)) + m01 + m10);
  out(0, 2) = out(2, 0) = s02 + dt * (G * (L(0, 2) + L(2, 0)) + m02 + m20);
  out(1, 2) = out(2, 1) = s12 + dt * (G * (L(1, 2) + L(2, 1)) + m12 + m21);
  return out;
}

std::unique_ptr<ConstitutiveModel> makeConstitutiveModel(const std::string& name, const MaterialParameters& m);
std::vector<std::string> constitutiveStyles();

}  // namespace landslide
