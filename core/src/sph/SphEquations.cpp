#include "landslide/sph/SphEquations.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <cmath>
#include <vector>

#include "landslide/ParallelFor.hpp"

namespace landslide {

SphEquations::SphEquations(const SmoothingKernel& kernel, const Domain& domain, const SphSettings& settings,
                           double spacing, double sound_speed)
    : kernel_(kernel), domain_(domain), settings_(settings), sound_speed_(sound_speed),
      w_spacing_(kernel.value(spacing)) {}

void SphEquations::computeArtificialStress(ParticleSet& p) const {
  if (settings_.artificial_stress <= 0.0) return;
  const double eps = settings_.artificial_stress;
  const int dim = domain_.dimension;
  parallelFor(0, p.size(), [&](std::size_t a) {
    // Only the in-plane block acts in the momentum equation, so 2D rotates the x-y block only.
    const int n = dim;
    Mat3 R = Mat3::Zero();
    const double inv_rho2 = 1.0 / (p.density[a] * p.density[a]);
    if (n == 2) {
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> es;
      es.computeDirect(p.stress[a].topLeftCorner<2, 2>());
      Eigen::Vector2d r;
      for (int i = 0; i < 2; ++i) r[i] = es.eigenvalues()[i] > 0.0 ? -eps * es.eigenvalues()[i] * inv_rho2 : 0.0;
      R.topLeftCorner<2, 2>() = es.eigenvectors() * r.asDiagonal() * es.eigenvectors().transpose();
    } else {
      Eigen::SelfAdjointEigenSolver<Mat3> es;
      es.computeDirect(p.stress[a]);
      Vec3 r;
      for (int i = 0; i < 3; ++i) r[i] = es.eigenvalues()[i] > 0.0 ? -eps * es.eigenvalues()[i] * inv_rho2 : 0.0;
      R = es.eigenvectors() * r.asDiagonal() * es.eigenvectors().transpose();
    }
    p.artificial_stress[a] = R;
  });
}

void SphEquations::computeForces(ParticleSet& p, const NeighbourList& neighbours) const {
  const double h = kernel_.smoothingLength();
  const double support2 = kernel_.supportRadius() * kernel_.supportRadius();
  const bool use_art_stress = settings_.artificial_stress > 0.0;
  const double n_exp = settings_.artificial_stress_exponent;
  std::vector<char> has_r(use_art_stress ? p.size() : 0);
  if (use_art_stress)
    parallelFor(0, p.size(), [&](std::size_t a) { has_r[a] = !p.artificial_stress[a].isZero(0.0); });

  pair_gradient_.resize(neighbours.pairSlots());
  parallelFor(0, p.soilCount(), [&](std::size_t a) {
    const Vec3& xa = p.position[a];
    const Vec3& va = p.velocity[a];
    const double rho_a = p.density[a];
    const Mat3 sa = p.stress[a] / (rho_a * rho_a);
    const bool has_r_a = use_art_stress && has_r[a];
    Vec3 acc = Vec3::Zero();
    std::size_t slot = neighbours.rowStart(a);
    for (int b : neighbours.of(a)) {
      Vec3& cached = pair_gradient_[slot++];
      cached.setZero();
      const Vec3 r = domain_.separation(xa, p.position[b]);
      const double d2 = r.squaredNorm();
      if (d2 >= support2) continue;
      const double d = std::sqrt(d2);
      const Vec3 gW = kernel_.gradient(r, d);
      cached = gW;
      const double rho_b = p.density[b];
      Mat3 T = sa + p.stress[b] / (rho_b * rho_b);  // eq. 2
      const double vr = (va - p.velocity[b]).dot(r);
      if (vr < 0.0) {  // Monaghan (1992) viscosity, approaching pairs only
        const double mu = h * vr / (d2 + 0.01 * h * h);
        const double Pi = (-settings_.viscosity_alpha * sound_speed_ * mu + settings_.viscosity_beta * mu * mu) /
                          (0.5 * (rho_a + rho_b));
        T.diagonal().array() -= Pi;
      }
      if (use_art_stress && (has_r_a || has_r[b])) {  // most soil is in compression: skip the pow
        const double f = kernel_.value(d) / w_spacing_;
        T += std::pow(f, n_exp) * (p.artificial_stress[a] + p.artificial_stress[b]);
      }
      acc.noalias() += p.mass[b] * T * gW;
    }
    p.acceleration[a] = acc;
  });
}

void SphEquations::computeStrainRates(ParticleSet& p, const NeighbourList& neighbours) const {
  const double support2 = kernel_.supportRadius() * kernel_.supportRadius();
  const int dim = domain_.dimension;
  parallelFor(0, p.soilCount(), [&](std::size_t a) {
    const Vec3& xa = p.position[a];
    const Vec3& va = p.velocity[a];
    double drho = 0.0;
    Mat3 L = Mat3::Zero();
    Mat3 B = Mat3::Zero();
    std::size_t slot = neighbours.rowStart(a);
    for (int b : neighbours.of(a)) {
      const Vec3& gW = pair_gradient_[slot++];
      const Vec3 r = domain_.separation(xa, p.position[b]);
      if (r.squaredNorm() >= support2) continue;  // the test computeForces made: the same pairs count
      const Vec3 vab = va - p.velocity[b];
      const double mb = p.mass[b];
      const double Vb = mb / p.density[b];
      drho += mb * vab.dot(gW);                  // eq. 1
      L.noalias() -= Vb * vab * gW.transpose();  // sum V_b (v_b - v_a) (x) grad W
      B.noalias() -= Vb * r * gW.transpose();    // sum V_b (x_b - x_a) (x) grad W, = I when consistent
    }
    if (settings_.gradient_correction) {
      if (dim == 2) B(2, 2) = 1.0;
      Eigen::FullPivLU<Mat3> lu(B);
      // Fall back to the plain gradient where the support is too sparse to invert.
      if (lu.isInvertible() && std::abs(B.determinant()) > 0.1) L = L * lu.inverse();
    }
    p.density_rate[a] = drho;
    p.velocity_gradient[a] = L;
  });
}

}  // namespace landslide
