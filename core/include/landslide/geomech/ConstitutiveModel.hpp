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
Mat3 jaumannElasticPredictor(const Mat3& stress, const Mat3& L, double dt, double shear_modulus,
                             double bulk_modulus);

std::unique_ptr<ConstitutiveModel> makeConstitutiveModel(const std::string& name, const MaterialParameters& m);
std::vector<std::string> constitutiveStyles();

}  // namespace landslide
