#include "landslide/sph/SphEquations.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>  // fixed-size inverse and determinant
#include <array>
#include <cmath>
#include <span>
#include <type_traits>
#include <vector>

#include "landslide/BalancedPartition.hpp"
#include "landslide/ParallelFor.hpp"
#include "landslide/sph/KernelDispatch.hpp"

namespace landslide {

SphEquations::SphEquations(const SmoothingKernel& kernel, const Domain& domain, const SphSettings& settings,
                           double spacing, double sound_speed)
    : kernel_(kernel), domain_(domain), settings_(settings), sound_speed_(sound_speed),
      art_factor_(kernel, spacing, settings.artificial_stress_exponent) {}

void SphEquations::computeArtificialStress(ParticleSet& p) const {
  if (settings_.artificial_stress <= 0.0) return;
  const double eps = settings_.artificial_stress;
  const int dim = domain_.dimension;
  artificial_stress_cuts_.parallelFor(0, p.size(), [&](std::size_t a) {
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

// One particle's record for the pair loops, written by computeForces: position (plane strain: x and y
// only, z is zero there), velocity at the force evaluation, density, mass, V = m / rho, sigma / rho^2.
template <int D>
struct PackedParticle {
  static constexpr int XD = D == 2 ? 2 : 3;
  static constexpr int kV = XD, kRho = XD + D, kM = kRho + 1, kVol = kM + 1, kS = kVol + 1, kStride = kS + D * D;
};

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
  const bool correct = settings_.gradient_correction;
  const std::size_t n = p.size();
  // What a pair reads of its neighbour b, once a particle and packed in one record (PackedParticle):
  // the pair used to evaluate the divisions once a pair, and to gather them from five arrays.
  using L = PackedParticle<D>;
  constexpr int XD = L::XD, kV = L::kV, kRho = L::kRho, kM = L::kM, kVol = L::kVol, kS = L::kS, kStride = L::kStride;
  pack_.resize(n * kStride);
  has_r_.resize(use_art_stress ? n : 0);
  parallelFor(0, n, [&](std::size_t b) {
    double* q = &pack_[b * kStride];
    const double rho = p.density[b];
    for (int k = 0; k < XD; ++k) q[k] = p.position[b][k];
    for (int k = 0; k < D; ++k) q[kV + k] = p.velocity[b][k];
    q[kRho] = rho;
    q[kM] = p.mass[b];
    q[kVol] = p.mass[b] / rho;
    Eigen::Map<MatD> scaled(q + kS);
    scaled = p.stress[b].template topLeftCorner<D, D>() / (rho * rho);
    if constexpr (D == 3) scaled *= p.mass[b];  // 3D sums m_b S_b grad W (see the pair loop)
    if (use_art_stress) has_r_[b] = !p.artificial_stress[b].isZero(0.0);
  });

  using VecX = Eigen::Matrix<double, XD, 1>;
  const std::size_t soil = p.soilCount();
  auto separation = [&](const double* qa, const double* qb) {
    if constexpr (D == 2) return VecD(Eigen::Map<const VecX>(qa) - Eigen::Map<const VecX>(qb));
    else return VecD(domain_.separation(Vec3(Eigen::Map<const VecX>(qa)), Vec3(Eigen::Map<const VecX>(qb))));
  };
  constexpr bool kHalf = D == 2;
  pair_weight_.resize(kHalf ? neighbours.pairSlots() : 0);
  pair_gradient_.resize(neighbours.pairSlots() * D);
  pair_index_.resize(kHalf ? 0 : neighbours.pairSlots());
  pair_end_.resize(kHalf ? 0 : soil);
  correction_.resize(kHalf ? 0 : soil * D * D);
  double* const pair_force = pair_gradient_.data();
  // What a soil row keeps: the sums of eq. 2, and in 3D the correction matrix and its in-support pairs
  // packed at the front of the row (neighbour and kernel gradient) for computeStrainRates, which then
  // visits only those. Plane strain's strain rates read the pair weights instead (strainRatesOf).
  // In 3D also what the row's own S_a and R_a multiply (sa_weight, ra_weight; applied at the row's end).
  struct RowSums {
    VecD acc, push, wall_normal, sa_weight, ra_weight;
    MatD Bd;
    std::size_t packed;
  };
  auto startRow = [](std::size_t first_slot) {
    return RowSums{VecD::Zero(), VecD::Zero(), VecD::Zero(), VecD::Zero(), VecD::Zero(), MatD::Zero(), first_slot};
  };
  // The outputs' data pointers and the flags are captured by value, after the resizes: captured by
  // reference (through the closure and this), they were loaded again for every pair, since the stores
  // into the packed pairs might have changed them as far as the compiler could tell.
  int* const index_out = pair_index_.data();
  double* const gradient_out = pair_gradient_.data();
  std::size_t* const end_out = pair_end_.data();
  double* const correction_out = correction_.data();
  auto packPair = [=](RowSums& s, int b, const double* qb, const VecD& r, const VecD& g) {
    index_out[s.packed] = b;
    Eigen::Map<VecD> packed_gradient(gradient_out + s.packed * D);
    packed_gradient = g;
    ++s.packed;
    // sum V_b (x_b - x_a) (x) grad W, = I when consistent: positions and volumes are those the strain
    // rates see (the kick between moves velocities only).
    if (correct) s.Bd.noalias() -= qb[kVol] * r * g.transpose();
  };
  auto addForce = [=, &p](RowSums& s, int b, const VecD& force) {
    if constexpr (FrictionWalls) {
      // Soil comes first in the particle set: only b past it can be a wall.
      if (static_cast<std::size_t>(b) >= soil && p.kind[b] == ParticleKind::FrictionWall) {
        const VecD nw = p.wall_normal[b].template head<D>();
        const VecD normal = force.dot(nw) * nw;
        s.acc += normal;
        s.push += normal;
        s.wall_normal += nw;
        return;
      }
    }
    s.acc += force;
  };
  auto finishRow = [=, &p](std::size_t a, const RowSums& s) {
    if constexpr (!kHalf) {
      end_out[a] = s.packed;
      Eigen::Map<MatD> correction(correction_out + a * D * D);
      correction = s.Bd;
    }
    p.acceleration[a].setZero();
    p.acceleration[a].template head<D>() = s.acc;
    if constexpr (FrictionWalls) {
      p.wall_push[a].setZero();
      p.wall_push[a].template head<D>() = s.push;
      p.wall_normal[a].setZero();
      if (s.wall_normal.squaredNorm() > 0.0) p.wall_normal[a].template head<D>() = s.wall_normal.normalized();
    }
  };

  // Plane strain evaluates each pair once (Newton's third law, as LAMMPS's half lists): the first pass
  // evaluates the pair terms of a and each neighbour b > a (the tail of a's sorted row) and writes, in
  // the pair's slot in either row, the kernel's derivative over r (zero outside the support) and the pair
  // force that row's particle receives; the second pass sums each soil row in its own order. The sums are
  // those of the loop over whole rows bit for bit (the pair terms are symmetric and the forces'
  // antisymmetric under negation, which rounds exactly), and so do not depend on the thread count.
  // The pair forces live in pair_gradient_ (3D packs its gradients there; plane strain's strain rates
  // take the weights and the positions instead).
  // 3D takes whole rows and sums each as it goes, in one pass: the second row's slot of a pair lies far
  // from the first's there (a hundred candidates a row), and the scattered writes made the 3D slice
  // slower (bench_sph_throughput --dimension 3 --spacing 0.5 --width 3: 0.28 -> 0.24-0.27 M
  // particle-steps/s), where plane strain gained 1.63 -> 2.1 M. Summing in the pair loop instead of
  // storing each force for a second pass gained the slice 6-8% (medians of 16 concurrent pairs), plane
  // strain unchanged (0.99). T is written once in the loop body, not as a lambda, and the row sums are
  // started in 3D only: either cost plane strain 2-3% in the pair pass's registers.
  pair_cuts_.parallelFor(0, soil, [&](std::size_t a) {
    const double* qa = &pack_[a * kStride];
    const Eigen::Map<const VecD> va(qa + kV);
    const double rho_a = qa[kRho], m_a = qa[kM];
    const Eigen::Map<const MatD> sa(qa + kS);  // plane strain's S_a (3D packs m_a S_a there, unused by its own row)
    const bool has_r_a = use_art_stress && has_r_[a];
    // 3D: the row's own S_a = sigma_a / rho_a^2, which its record does not hold (m_a S_a there).
    const Mat3 own_s = kHalf ? Mat3() : Mat3(p.stress[a] / (rho_a * rho_a));
    // The constants and outputs as the body's own locals and restrict pointers: captured by reference,
    // and with the stores through pair_weight_ and pair_force free to alias them, the kernel's constants
    // were loaded again once a pair.
    const std::conditional_t<std::is_abstract_v<K>, const K&, const K> kern = kernel;  // a concrete one by value
    const double alpha_c = settings_.viscosity_alpha * sound_speed_, beta = settings_.viscosity_beta;
    const double hh = h, eta2 = 0.01 * h * h, s2 = support2;
    const std::span<const int> row = neighbours.of(a);
    const std::size_t start = neighbours.rowStart(a), end = start + row.size();
    double* __restrict const weight = pair_weight_.data();
    double* __restrict const force = pair_force;
    RowSums sums;  // 3D: the row summed as it goes (left unset in plane strain, where it is not used)
    // 3D: the row's in-support neighbours first gathered with their separations, without a branch (the
    // count steps on d2 < support^2), then evaluated one after another: which candidates of a row lie
    // in the support is random once the flow has mixed the particles, and a branch on it mispredicted.
    // (Plane strain writes out-of-support slots' zeros instead: its strain rates read every slot.)
    std::size_t near = 0;
    const int* near_index = nullptr;
    const double* near_r = nullptr;  // each: r, then d2
    if constexpr (!kHalf) {
      thread_local std::vector<int> index_scratch;
      thread_local std::vector<double> r_scratch;
      sums = startRow(start);
      // Grown only: resized to each row's length, a row longer than the one before zero-filled the rest.
      if (index_scratch.size() < row.size()) {
        index_scratch.resize(row.size());
        r_scratch.resize(row.size() * (D + 1));
      }
      for (const int b : row) {
        const VecD r = separation(qa, &pack_[static_cast<std::size_t>(b) * kStride]);
        const double d2 = r.squaredNorm();
        index_scratch[near] = b;
        double* out = &r_scratch[near * (D + 1)];
        for (int k = 0; k < D; ++k) out[k] = r[k];
        out[D] = d2;
        near += d2 < s2;
      }
      near_index = index_scratch.data();
      near_r = r_scratch.data();
    }
    for (std::size_t i = kHalf ? neighbours.firstAbove(a) : 0; i < (kHalf ? end : near); ++i) {
      const std::size_t slot = i;  // plane strain: the slot in the neighbour list
      std::size_t b;
      VecD r;
      double d2;
      if constexpr (kHalf) {
        b = static_cast<std::size_t>(row[slot - start]);
        r = separation(qa, &pack_[b * kStride]);
        d2 = r.squaredNorm();
      } else {
        b = static_cast<std::size_t>(near_index[i]);
        r = Eigen::Map<const VecD>(&near_r[i * (D + 1)]);
        d2 = near_r[i * (D + 1) + D];
      }
      const bool b_soil = kHalf && b < soil;
      const std::size_t mirror = b_soil ? neighbours.mirror(slot) : 0;
      const double* qb = &pack_[b * kStride];
      if constexpr (kHalf) {
        if (d2 >= s2) {
          // A zero force too, so that the row sums and the strain rates add such a slot's exact zeros
          // instead of branching on it: once the flow has mixed the particles, which slots of a row lie
          // outside the support is random, and the mispredicted branches cost more than the adds.
          weight[slot] = 0.0;
          force[slot * D] = force[slot * D + 1] = 0.0;
          if (b_soil) {
            weight[mirror] = 0.0;
            force[mirror * D] = force[mirror * D + 1] = 0.0;
          }
          continue;
        }
      }
      const double d = std::sqrt(d2);
      const double w = SmoothingKernel::gradientWeightOf(kern, d);  // grad W = w r
      if constexpr (!kHalf) {
        if (w == 0.0) continue;  // coincident: no direction
      }
      const VecD g = w * r;
      const double rho_b = qb[kRho];
      const double vr = (va - Eigen::Map<const VecD>(qb + kV)).dot(r);
      // Monaghan (1992) viscosity, approaching pairs only: mu = h vr / (r^2 + 0.01 h^2),
      // Pi = (-alpha c mu + beta mu^2) / rho_ab over one division.
      auto viscosity = [&] {
        const double x = hh * vr, q = d2 + eta2;
        return x * (beta * x - alpha_c * q) / (q * q * (0.5 * (rho_a + rho_b)));
      };
      const bool art = use_art_stress && (has_r_a || has_r_[b]);
      if constexpr (!kHalf) {
        // 3D: eq. 2's sum_b m_b (S_a + S_b + Pi I + f^n (R_a + R_b)) grad W with the row's own S_a and R_a
        // taken out of it (they multiply sum_b m_b grad W and sum_b f^n m_b grad W, finishRow): a pair
        // then costs m_b S_b grad W, with m_b S_b packed once a particle, instead of building the pair's
        // tensor T and its product. The same sum, rounded in another order.
        const VecD mg = qb[kM] * g;
        const Eigen::Map<const MatD> msb(qb + kS);  // m_b S_b
        VecD fb = msb.col(0) * g[0];
        for (int j = 1; j < D; ++j) fb += msb.col(j) * g[j];
        if (vr < 0.0) fb -= viscosity() * mg;
        VecD ra_part = VecD::Zero();  // what R_a multiplies (R_a is zero unless has_r_a)
        if (art) {
          const double f = art_factor_(d);
          if (has_r_[b]) fb += f * (p.artificial_stress[b] * mg);
          if (has_r_a) ra_part = f * mg;
        }
        packPair(sums, static_cast<int>(b), qb, r, g);
        if constexpr (FrictionWalls) {
          if (b >= soil && p.kind[b] == ParticleKind::FrictionWall) {
            // A friction wall takes only the normal part of the pair's whole force.
            VecD whole = fb + own_s * mg;
            if (has_r_a) whole += p.artificial_stress[a] * ra_part;
            addForce(sums, static_cast<int>(b), whole);
            continue;
          }
        }
        sums.acc += fb;
        sums.sa_weight += mg;
        sums.ra_weight += ra_part;
        continue;
      }
      // Plane strain: the pair's T (eq. 2), once for both ends. The artificial stress's weight f^n
      // (most soil is in compression: none then) from its table, where T needs it.
      const Eigen::Map<const MatD> sb(qb + kS);
      MatD T = sa + sb;
      // Whole packets (the off-diagonal terms minus an exact zero), not a scalar store into T that its
      // packet loads then wait on: the same values.
      if (vr < 0.0) T -= viscosity() * MatD::Identity();
      if (art) {
        const double art_factor = art_factor_(d);
        const auto ra = p.artificial_stress[a].template topLeftCorner<D, D>();
        const auto rb = p.artificial_stress[b].template topLeftCorner<D, D>();
        T += art_factor * (ra + rb);
      }
      weight[slot] = w;
      Eigen::Map<VecD> force_a(force + slot * D);
      force_a = qb[kM] * T * g;  // m T grad W
      if (b_soil) {
        const VecD g_b = -g;  // grad_b W_ba
        weight[mirror] = w;
        Eigen::Map<VecD> force_b(force + mirror * D);
        force_b = m_a * T * g_b;
      }
    }
    if constexpr (!kHalf) {
      // The row's own terms of eq. 2, taken out of its sum: S_a sum_b m_b grad W, R_a sum_b f^n m_b grad W.
      sums.acc += own_s * sums.sa_weight;
      if (has_r_a) sums.acc += p.artificial_stress[a] * sums.ra_weight;
      finishRow(a, sums);
    }
  });
  if constexpr (kHalf) row_sum_cuts_.parallelFor(0, soil, [&](std::size_t a) {
    const double* const weight = pair_weight_.data();
    // The row's own copies of the accumulation and of the forces' pointer: reached through the closure
    // (a reference), the compiler loaded them again every slot.
    const auto add = addForce;
    const double* const forces = pair_force;
    std::size_t slot = neighbours.rowStart(a);
    RowSums sums = startRow(slot);
    for (int b : neighbours.of(a)) {
      const std::size_t s = slot++;
      if constexpr (FrictionWalls) {
        if (weight[s] == 0.0) continue;  // outside the support: no wall normal to count
      }
      add(sums, b, Eigen::Map<const VecD>(forces + s * D));  // m_b T grad W
    }
    finishRow(a, sums);
  });
}

template <int D>
void SphEquations::strainRatesOf(ParticleSet& p, const NeighbourList& neighbours) const {
  using MatD = Eigen::Matrix<double, D, D>;
  using VecD = Eigen::Matrix<double, D, 1>;
  using L = PackedParticle<D>;
  const bool correct = settings_.gradient_correction;
  strain_rate_cuts_.parallelFor(0, p.soilCount(), [&](std::size_t a) {
    const VecD va = p.velocity[a].template head<D>();
    double drho = 0.0;
    MatD Ld = MatD::Zero();
    auto addPair = [&](std::size_t b, const double* qb, const VecD& g) {
      const VecD vab = va - p.velocity[b].template head<D>();  // the kicked velocities
      drho += qb[L::kM] * vab.dot(g);                         // eq. 1
      Ld.noalias() -= qb[L::kVol] * vab * g.transpose();      // sum V_b (v_b - v_a) (x) grad W
    };
    MatD Bd;
    if constexpr (D == 2) {
      // Plane strain: the row's slots with their kernel weights from the pair pass (zero outside the
      // support), grad W = w r from the packed positions, which have not moved since, and the correction
      // sum here too. Packing the in-support pairs in the force pass for this loop, and reading them
      // back, cost more than evaluating r again.
      const double* const pack = pack_.data();
      const double* const weight = pair_weight_.data();
      const double* qa = pack + a * L::kStride;
      Bd.setZero();
      std::size_t slot = neighbours.rowStart(a);
      for (int nb : neighbours.of(a)) {
        const double w = weight[slot++];  // zero outside the support: exact zeros, no branch
        const std::size_t b = static_cast<std::size_t>(nb);
        const double* qb = pack + b * L::kStride;
        const VecD r = Eigen::Map<const VecD>(qa) - Eigen::Map<const VecD>(qb);
        const VecD g = w * r;
        // sum V_b (x_b - x_a) (x) grad W, = I when consistent
        if (correct) Bd.noalias() -= qb[L::kVol] * r * g.transpose();
        addPair(b, qb, g);
      }
    } else {
      for (std::size_t slot = neighbours.rowStart(a); slot < pair_end_[a]; ++slot) {
        const std::size_t b = static_cast<std::size_t>(pair_index_[slot]);
        addPair(b, &pack_[b * L::kStride], VecD(Eigen::Map<const VecD>(&pair_gradient_[slot * D])));
      }
      Bd = Eigen::Map<const MatD>(&correction_[a * D * D]);
    }
    // The closed-form (cofactor) inverse of the D x D block: a full-pivot LU of the 3 x 3 went through
    // Eigen's general triangular solves and was 18% of a plane-strain step. Where the support is too
    // sparse to invert, the plain gradient.
    if (correct && std::abs(Bd.determinant()) > 0.1) Ld = Ld * Bd.inverse();
    p.density_rate[a] = drho;
    // Written in place: a 3 x 3 built on the stack and copied out was loaded back across two of its own
    // part-overlapping stores (a store-forwarding stall on each particle, a sixth of this loop's samples).
    Mat3& L = p.velocity_gradient[a];
    L.setZero();
    L.template topLeftCorner<D, D>() = Ld;
  });
}

}  // namespace landslide
