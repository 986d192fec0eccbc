#pragma once
// The SPH right-hand sides for soil particles: continuity (eq. 1), velocity gradient and
// momentum (eq. 2) with Monaghan artificial viscosity and the artificial-stress tensile correction.
#include <vector>

#include "landslide/BalancedPartition.hpp"
#include "landslide/Domain.hpp"
#include "landslide/sph/ArtificialStressFactor.hpp"
#include "landslide/sph/NeighbourList.hpp"
#include "landslide/sph/ParticleSet.hpp"
#include "landslide/sph/SmoothingKernel.hpp"

namespace landslide {

struct SphSettings {
  double viscosity_alpha = 0.1;        // Monaghan (1992) linear term
  double viscosity_beta = 0.0;         // quadratic term
  double artificial_stress = 0.3;      // epsilon of Gray, Monaghan & Swift (2001); 0 disables
  double artificial_stress_exponent = 2.55;  // n in f^n, f = W(r)/W(dx)
  bool gradient_correction = true;     // Randles & Libersky (1996) correction of the velocity gradient
};

class SphEquations {
 public:
  SphEquations(const SmoothingKernel& kernel, const Domain& domain, const SphSettings& settings,
               double spacing, double sound_speed);

  // R_a from the tensile principal stresses of every particle (soil and boundary).
  void computeArtificialStress(ParticleSet& p) const;
  // Internal-force part of the acceleration of soil particles (eq. 2). Of a friction wall's pair force
  // only the normal part acts (its Coulomb friction is WallBoundary::applyFriction's); that normal part
  // is also summed into wall_push, and the walls' mean normal set as the particle's wall_normal.
  void computeForces(ParticleSet& p, const NeighbourList& neighbours) const;
  // density_rate (eq. 1) and velocity_gradient of soil particles, from the current velocities. It must
  // follow computeForces on the same positions and neighbour list (the step's order: kick, then strain
  // rates, then drift): it reuses the kernel gradients computed there instead of evaluating them again.
  void computeStrainRates(ParticleSet& p, const NeighbourList& neighbours) const;

 private:
  template <int D, bool FrictionWalls, class K>
  void forcesOf(const K& kernel, ParticleSet& p, const NeighbourList& neighbours) const;
  template <int D>
  void strainRatesOf(ParticleSet& p, const NeighbourList& neighbours) const;

  const SmoothingKernel& kernel_;
  Domain domain_;
  SphSettings settings_;
  double sound_speed_;
  ArtificialStressFactor art_factor_;  // f^n, f = W(r) / W(dx)
  // Per-step scratch of computeForces, read again by computeStrainRates (the positions and densities do
  // not change between the two): per particle a packed record (x, v, rho, m, V = m/rho, sigma/rho^2);
  // in 3D, per soil particle the correction sum B (D x D) and the end of its packed in-support pairs, and
  // per pair slot the neighbour and its kernel gradient (D values).
  mutable std::vector<double> pack_;
  mutable std::vector<char> has_r_;
  mutable std::vector<double> correction_;
  mutable std::vector<std::size_t> pair_end_;
  // Plane strain, per pair slot, from the pass that evaluates each pair once: the kernel's derivative
  // over r (zero outside the support), which the strain rates read again, and in pair_gradient_ the force
  // m_b T grad W the row's particle receives, which the row sums add up.
  mutable std::vector<double> pair_weight_;
  mutable std::vector<int> pair_index_;
  mutable std::vector<double> pair_gradient_;
  // Each heavy loop's split between the threads, learned from its last runs (BalancedPartition).
  mutable BalancedPartition artificial_stress_cuts_, pair_cuts_, row_sum_cuts_, strain_rate_cuts_;
};

}  // namespace landslide
