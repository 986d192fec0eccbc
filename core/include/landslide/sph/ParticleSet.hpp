#pragma once
// Particles as structure-of-arrays: one std::vector per field, soil particles first
// ([0, soilCount())), boundary particles after them. Loops over soil never test a kind.
#include <cstddef>
#include <vector>

#include "landslide/Types.hpp"

namespace landslide {

class ParticleSet {
 public:
  // Field storage; all vectors have size() entries.
  std::vector<std::int64_t> id;
  std::vector<ParticleKind> kind;
  std::vector<Vec3> position;
  std::vector<Vec3> initial_position;
  std::vector<Vec3> velocity;
  std::vector<Vec3> acceleration;
  // Outward normal of a roller or friction wall particle; of a soil particle, the mean outward normal of
  // the friction walls around it (from computeForces; zero elsewhere).
  std::vector<Vec3> wall_normal;
  // Of a soil particle: the normal push (acceleration) of the friction walls around it, which their
  // Coulomb friction is proportional to; from computeForces, zero without friction walls.
  std::vector<Vec3> wall_push;
  std::vector<double> mass;
  std::vector<double> density;
  std::vector<double> density_rate;
  std::vector<Mat3> stress;              // Cauchy stress, tension positive
  std::vector<Mat3> velocity_gradient;   // L_ij = dv_i/dx_j
  std::vector<Mat3> artificial_stress;   // R of Gray, Monaghan & Swift (2001)
  std::vector<double> plastic_strain;            // accumulated equivalent plastic shear strain
  std::vector<double> plastic_strain_rate;       // equivalent plastic shear strain rate (1/s)
  std::vector<double> von_mises_plastic_strain;  // sqrt(2/3 e_p:e_p), as in Figure 3 of the paper

  std::size_t size() const { return position.size(); }
  std::size_t soilCount() const { return soil_count_; }
  std::size_t boundaryCount() const { return size() - soil_count_; }
  bool hasFrictionWalls() const { return has_friction_walls_; }

  // Appends one particle with zero velocity and stress. Soil must be added before any boundary.
  void add(ParticleKind k, const Vec3& x, double m, double rho, const Vec3& normal = Vec3::Zero());

  // Sets the initial positions (displacement reference) to the current ones.
  void resetDisplacementReference() { initial_position = position; }

 private:
  std::size_t soil_count_ = 0;
  bool has_friction_walls_ = false;
};

}  // namespace landslide
