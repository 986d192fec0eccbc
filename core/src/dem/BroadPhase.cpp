#include "landslide/dem/BroadPhase.hpp"

#include <algorithm>
#include <cmath>

#include "landslide/ParallelFor.hpp"

namespace landslide::dem {

void BroadPhase::candidatePairs(const DemParticles& p, const Domain& domain,
                                std::vector<std::pair<std::uint32_t, std::uint32_t>>& pairs, double skin) {
  pairs.clear();
  const std::size_t n = p.size();
  if (n < 2) return;
  Vec3 lo = Vec3::Constant(1e300), hi = Vec3::Constant(-1e300);
  for (const Vec3& x : p.position) {
    lo = lo.cwiseMin(x);
    hi = hi.cwiseMax(x);
  }
  double cell = 2.0 * p.maxBoundingRadius() + skin;
  // Few, large cells when particles are spread far apart: the grid stays O(n).
  Vec3 extent = (hi - lo).cwiseMax(Vec3::Constant(cell));
  auto cellsFor = [&](double c) {
    const double nx = std::floor(extent.x() / c) + 1, ny = std::floor(extent.y() / c) + 1;
    const double nz = domain.periodic_z ? std::max(1.0, std::floor(domain.width / c)) : std::floor(extent.z() / c) + 1;
    return nx * ny * nz;
  };
  while (cellsFor(cell) > 4.0 * n + 1000.0) cell *= 1.5;
  const long nx = static_cast<long>(std::floor(extent.x() / cell)) + 1;
  const long ny = static_cast<long>(std::floor(extent.y() / cell)) + 1;
  long nz;
  double cz;
  if (domain.periodic_z) {
    nz = static_cast<long>(std::floor(domain.width / cell));
    if (nz < 3) nz = 1;  // fewer than three cells across the period: one cell, minimum image decides
    cz = domain.width / nz;
  } else {
    nz = static_cast<long>(std::floor(extent.z() / cell)) + 1;
    cz = cell;
  }
  const std::size_t ncells = static_cast<std::size_t>(nx * ny * nz);
  auto cellOf = [&](const Vec3& x, long& ix, long& iy, long& iz) {
    ix = std::clamp(static_cast<long>((x.x() - lo.x()) / cell), 0L, nx - 1);
    iy = std::clamp(static_cast<long>((x.y() - lo.y()) / cell), 0L, ny - 1);
    if (domain.periodic_z) {
      double z = x.z() - domain.width * std::floor(x.z() / domain.width);
      iz = std::clamp(static_cast<long>(z / cz), 0L, nz - 1);
    } else {
      iz = std::clamp(static_cast<long>((x.z() - lo.z()) / cz), 0L, nz - 1);
    }
  };
  cell_start_.assign(ncells + 1, 0);
  std::vector<std::uint32_t> cell_of(n);
  for (std::size_t i = 0; i < n; ++i) {
    long ix, iy, iz;
    cellOf(p.position[i], ix, iy, iz);
    cell_of[i] = static_cast<std::uint32_t>((ix * ny + iy) * nz + iz);
    ++cell_start_[cell_of[i] + 1];
  }
  for (std::size_t c = 0; c < ncells; ++c) cell_start_[c + 1] += cell_start_[c];
  cell_items_.resize(n);
  {
    std::vector<std::uint32_t> fill(cell_start_.begin(), cell_start_.end() - 1);
    for (std::size_t i = 0; i < n; ++i) cell_items_[fill[cell_of[i]]++] = static_cast<std::uint32_t>(i);
  }
  per_particle_.resize(n);
  // Periodic with one cell across the period: that cell is every neighbour. Otherwise the cells on both
  // sides in z (a non-periodic slice two cells thick has neighbours in the other one).
  const long zr = domain.periodic_z && nz < 3 ? 0 : 1;
  parallelFor(0, n, [&](std::size_t i) {
    auto& out = per_particle_[i];
    out.clear();
    long ix, iy, iz;
    cellOf(p.position[i], ix, iy, iz);
    const double ri = p.shape[i].boundingRadius() + skin;
    for (long dx = -1; dx <= 1; ++dx) {
      const long jx = ix + dx;
      if (jx < 0 || jx >= nx) continue;
      for (long dy = -1; dy <= 1; ++dy) {
        const long jy = iy + dy;
        if (jy < 0 || jy >= ny) continue;
        for (long dz = -zr; dz <= zr; ++dz) {
          long jz = iz + dz;
          if (domain.periodic_z) jz = (jz + nz) % nz;
          else if (jz < 0 || jz >= nz) continue;
          const std::size_t c = static_cast<std::size_t>((jx * ny + jy) * nz + jz);
          for (std::uint32_t k = cell_start_[c]; k < cell_start_[c + 1]; ++k) {
            const std::uint32_t j = cell_items_[k];
            if (j <= i) continue;
            const double reach = ri + p.shape[j].boundingRadius();
            if (domain.separation(p.position[j], p.position[i]).squaredNorm() < reach * reach) out.push_back(j);
          }
        }
      }
    }
    std::sort(out.begin(), out.end());
  });
  for (std::size_t i = 0; i < n; ++i)
    for (std::uint32_t j : per_particle_[i]) pairs.emplace_back(static_cast<std::uint32_t>(i), j);
}

}  // namespace landslide::dem
