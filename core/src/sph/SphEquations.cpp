#include "landslide/sph/SphEquations.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>  // fixed-size inverse and determinant
#include <cmath>
#include <vector>

#include "landslide/ParallelFor.hpp"
#include "landslide/sph/CubicSplineKernel.hpp"
#include "landslide/sph/WendlandC2Kernel.hpp"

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
    // Most soil is in compression everywhere: where Gershgorin's bound puts every principal stress
    // clearly below zero (by more than rounding), R is zero without the eigen-solve.
    const Mat3& s = p.stress[a];
    double bound = -INFINITY, scale = 0.0;
    for (int i = 0; i < n; ++i) {
      double row = s(i, i);
      for (int j = 0; j < n; ++j) {
        if (j != i) row += std::abs(s(i, j));
        scale += std::abs(s(i, j));
      }
      bound = std::max(bound, row);
    }
    if (bound < -1e-9 * scale) {
      p.artificial_stress[a] = R;
      return;
    }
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

namespace {

// Runs `fn` with the kernel as its own class, so that the pair loops inline its derivative instead of
// calling it through the vtable once a pair (7% of a plane-strain step in the profile).
template <class Fn>
void withKernelClass(const SmoothingKernel& k, Fn&& fn) {
  if (const auto* w = dynamic_cast<const WendlandC2Kernel*>(&k)) fn(*w);
  else if (const auto* c = dynamic_cast<const CubicSplineKernel*>(&k)) fn(*c);
  else fn(k);
}

}  // namespace

// The pair loops are written once for the D x D block that acts: in plane strain (D = 2) every z
// component of r, grad W and v is zero, and the stress has no xz, yz, so the 3 x 3 products only added
// exact zeros to the in-plane sums. Skipping them leaves those sums bitwise the same.
void SphEquations::computeForces(ParticleSet& p, const NeighbourList& neighbours) const {
  withKernelClass(kernel_, [&](const auto& k) {
    const bool fw = p.hasFrictionWalls();
    if (domain_.dimension == 2) fw ? forcesOf<2, true>(k, p, neighbours) : forcesOf<2, false>(k, p, neighbours);
    else fw ? forcesOf<3, true>(k, p, neighbours) : forcesOf<3, false>(k, p, neighbours);
  });
}

void SphEquations::computeStrainRates(ParticleSet& p, const NeighbourList& neighbours) const {
  if (domain_.dimension == 2) strainRatesOf<2>(p, neighbours);
  else strainRatesOf<3>(p, neighbours);
}

template <int D, bool FrictionWalls, class K>
void SphEquations::forcesOf(const K& kernel, ParticleSet& p, const NeighbourList& neighbours) const {
  using MatD = Eigen::Matrix<double, D, D>;
  using VecD = Eigen::Matrix<double, D, 1>;
  const double h = kernel.smoothingLength();
  const double support2 = kernel.supportRadius() * kernel.supportRadius();
  const bool use_art_stress = settings_.artificial_stress > 0.0;
  const double n_exp = settings_.artificial_stress_exponent;
  std::vector<char> has_r(use_art_stress ? p.size() : 0);
  if (use_art_stress)
    parallelFor(0, p.size(), [&](std::size_t a) { has_r[a] = !p.artificial_stress[a].isZero(0.0); });

  pair_gradient_.resize(neighbours.pairSlots());
  parallelFor(0, p.soilCount(), [&](std::size_t a) {
    const Vec3& xa = p.position[a];
    const VecD va = p.velocity[a].template head<D>();
    const double rho_a = p.density[a];
    const MatD sa = p.stress[a].template topLeftCorner<D, D>() / (rho_a * rho_a);
    const bool has_r_a = use_art_stress && has_r[a];
    VecD acc = VecD::Zero();
    VecD push = VecD::Zero(), wall_normal = VecD::Zero();
    std::size_t slot = neighbours.rowStart(a);
    for (int b : neighbours.of(a)) {
      Vec3& cached = pair_gradient_[slot++];
      cached.setZero();
      const Vec3 r = domain_.separation(xa, p.position[b]);
      const double d2 = r.squaredNorm();
      if (d2 >= support2) continue;
      const double d = std::sqrt(d2);
      const Vec3 gW = SmoothingKernel::gradientOf(kernel, r, d);
      cached = gW;
      const VecD g = gW.template head<D>();
      const double rho_b = p.density[b];
      MatD T = sa + p.stress[b].template topLeftCorner<D, D>() / (rho_b * rho_b);  // eq. 2
      const double vr = (va - p.velocity[b].template head<D>()).dot(r.template head<D>());
      if (vr < 0.0) {  // Monaghan (1992) viscosity, approaching pairs only
        const double mu = h * vr / (d2 + 0.01 * h * h);
        const double Pi = (-settings_.viscosity_alpha * sound_speed_ * mu + settings_.viscosity_beta * mu * mu) /
                          (0.5 * (rho_a + rho_b));
        // As a whole-matrix update (the off-diagonal terms minus an exact zero), not two scalar stores
        // into T that its packet loads then wait on: the same values, a third of the pair loop's time.
        T -= Pi * MatD::Identity();
      }
      if (use_art_stress && (has_r_a || has_r[b])) {  // most soil is in compression: skip the pow
        const double f = kernel.value(d) / w_spacing_;
        T += std::pow(f, n_exp) *
             (p.artificial_stress[a].template topLeftCorner<D, D>() + p.artificial_stress[b].template topLeftCorner<D, D>());
      }
      if constexpr (FrictionWalls) {
        if (p.kind[b] == ParticleKind::FrictionWall) {
          const VecD n = p.wall_normal[b].template head<D>();
          const VecD normal = (p.mass[b] * T * g).dot(n) * n;
          acc += normal;
          push += normal;
          wall_normal += n;
          continue;
        }
      }
      acc.noalias() += p.mass[b] * T * g;
    }
    p.acceleration[a].setZero();
    p.acceleration[a].template head<D>() = acc;
    if constexpr (FrictionWalls) {
      p.wall_push[a].setZero();
      p.wall_push[a].template head<D>() = push;
      p.wall_normal[a].setZero();
      if (wall_normal.squaredNorm() > 0.0) p.wall_normal[a].template head<D>() = wall_normal.normalized();
    }
  });
}

template <int D>
void SphEquations::strainRatesOf(ParticleSet& p, const NeighbourList& neighbours) const {
  using MatD = Eigen::Matrix<double, D, D>;
  using VecD = Eigen::Matrix<double, D, 1>;
  const double support2 = kernel_.supportRadius() * kernel_.supportRadius();
  parallelFor(0, p.soilCount(), [&](std::size_t a) {
    const Vec3& xa = p.position[a];
    const VecD va = p.velocity[a].template head<D>();
    double drho = 0.0;
    MatD Ld = MatD::Zero();
    MatD Bd = MatD::Zero();
    std::size_t slot = neighbours.rowStart(a);
    for (int b : neighbours.of(a)) {
      const VecD g = pair_gradient_[slot++].template head<D>();
      const Vec3 r = domain_.separation(xa, p.position[b]);
      if (r.squaredNorm() >= support2) continue;  // the test computeForces made: the same pairs count
      const VecD vab = va - p.velocity[b].template head<D>();
      const double mb = p.mass[b];
      const double Vb = mb / p.density[b];
      drho += mb * vab.dot(g);                               // eq. 1
      Ld.noalias() -= Vb * vab * g.transpose();              // sum V_b (v_b - v_a) (x) grad W
      Bd.noalias() -= Vb * r.template head<D>() * g.transpose();  // sum V_b (x_b - x_a) (x) grad W, = I when consistent
    }
    // The closed-form (cofactor) inverse of the D x D block: a full-pivot LU of the 3 x 3 went through
    // Eigen's general triangular solves and was 18% of a plane-strain step. Where the support is too
    // sparse to invert, the plain gradient.
    if (settings_.gradient_correction && std::abs(Bd.determinant()) > 0.1) Ld = Ld * Bd.inverse();
    Mat3 L = Mat3::Zero();
    L.template topLeftCorner<D, D>() = Ld;
    p.density_rate[a] = drho;
    p.velocity_gradient[a] = L;
  });
}

}  // namespace landslide
