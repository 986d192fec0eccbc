#include "landslide/sph/NeighbourList.hpp"

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace landslide {

NeighbourList::NeighbourList(const Domain& domain, double cutoff, double skin)
    : domain_(domain), cutoff_(cutoff), skin_(skin) {
  if (!(cutoff > 0.0) || skin < 0.0) throw std::invalid_argument("NeighbourList: bad cutoff or skin");
  if (domain.periodic_z && domain.width < 2.0 * (cutoff + skin))
    throw std::invalid_argument("NeighbourList: periodic width must be at least twice the search radius");
}

bool NeighbourList::needsRebuild(const std::vector<Vec3>& positions) const {
  return domain_.anyMovedFurtherThan(positions, built_positions_, 0.5 * skin_);
}

bool NeighbourList::update(const std::vector<Vec3>& positions) {
  if (!needsRebuild(positions)) return false;
  build(positions);
  return true;
}

std::size_t NeighbourList::firstAbove(std::size_t a) const {
  const auto row = indices_.begin() + offsets_[a], end = indices_.begin() + offsets_[a + 1];
  return static_cast<std::size_t>(std::upper_bound(row, end, static_cast<int>(a)) - indices_.begin());
}

void NeighbourList::build(const std::vector<Vec3>& positions) {
  const std::size_t n = positions.size();
  const double radius = cutoff_ + skin_;
  const double radius2 = radius * radius;
  const int dims = domain_.dimension;

  Vec3 lo = Vec3::Constant(std::numeric_limits<double>::max());
  Vec3 hi = Vec3::Constant(std::numeric_limits<double>::lowest());
  for (const Vec3& x : positions) {
    lo = lo.cwiseMin(x);
    hi = hi.cwiseMax(x);
  }
  if (n == 0) lo = hi = Vec3::Zero();
  std::array<int, 3> ncell{1, 1, 1};
  for (int d = 0; d < dims; ++d) ncell[d] = std::max(1, static_cast<int>((hi[d] - lo[d]) / radius) + 1);
  double zcell = radius;
  if (domain_.periodic_z) {
    lo.z() = 0.0;
    ncell[2] = std::max(1, static_cast<int>(std::floor(domain_.width / radius)));
    zcell = domain_.width / ncell[2];
  }
  auto cellCoord = [&](const Vec3& x) {
    std::array<int, 3> c{0, 0, 0};
    for (int d = 0; d < dims; ++d) {
      const double size = (d == 2) ? zcell : radius;
      double xd = x[d];
      if (d == 2 && domain_.periodic_z) xd -= domain_.width * std::floor(xd / domain_.width);
      c[d] = std::clamp(static_cast<int>((xd - lo[d]) / size), 0, ncell[d] - 1);
    }
    return c;
  };
  auto cellIndex = [&](const std::array<int, 3>& c) { return (c[2] * ncell[1] + c[1]) * ncell[0] + c[0]; };

  // Counting sort of particles into cells.
  const std::size_t cells = static_cast<std::size_t>(ncell[0]) * ncell[1] * ncell[2];
  std::vector<int> cell_of(n);
  std::vector<std::size_t> cell_start(cells + 1, 0);
  for (std::size_t i = 0; i < n; ++i) {
    cell_of[i] = cellIndex(cellCoord(positions[i]));
    ++cell_start[cell_of[i] + 1];
  }
  for (std::size_t c = 0; c < cells; ++c) cell_start[c + 1] += cell_start[c];
  std::vector<int> sorted(n);
  {
    std::vector<std::size_t> fill(cell_start.begin(), cell_start.end() - 1);
    for (std::size_t i = 0; i < n; ++i) sorted[fill[cell_of[i]]++] = static_cast<int>(i);
  }

  // Neighbouring cell offsets; in z a periodic wrap may map several offsets onto one cell.
  std::vector<int> zoffsets;
  if (dims == 3) {
    if (domain_.periodic_z && ncell[2] < 3)
      for (int k = 0; k < ncell[2]; ++k) zoffsets.push_back(k);  // absolute cells, see below
    else
      zoffsets = {-1, 0, 1};
  } else {
    zoffsets = {0};
  }
  const bool absolute_z = dims == 3 && domain_.periodic_z && ncell[2] < 3;

  auto visit = [&](std::size_t a, auto&& emit) {
    const auto c = cellCoord(positions[a]);
    for (int dz : zoffsets) {
      int cz = absolute_z ? dz : c[2] + dz;
      if (dims == 3) {
        if (domain_.periodic_z) cz = (cz % ncell[2] + ncell[2]) % ncell[2];
        else if (cz < 0 || cz >= ncell[2]) continue;
      }
      for (int dy = -1; dy <= 1; ++dy) {
        const int cy = c[1] + dy;
        if (cy < 0 || cy >= ncell[1]) continue;
        for (int dx = -1; dx <= 1; ++dx) {
          const int cx = c[0] + dx;
          if (cx < 0 || cx >= ncell[0]) continue;
          const int cell = cellIndex({cx, cy, cz});
          for (std::size_t s = cell_start[cell]; s < cell_start[cell + 1]; ++s) {
            const int b = sorted[s];
            if (static_cast<std::size_t>(b) == a) continue;
            if (domain_.separation(positions[a], positions[b]).squaredNorm() < radius2) emit(b);
          }
        }
      }
    }
  };

  std::vector<std::size_t> counts(n, 0);
  count_cuts_.parallelFor(0, n, [&](std::size_t a) {
    std::size_t k = 0;
    visit(a, [&](int) { ++k; });
    counts[a] = k;
  });
  offsets_.assign(n + 1, 0);
  for (std::size_t a = 0; a < n; ++a) offsets_[a + 1] = offsets_[a] + counts[a];
  indices_.resize(offsets_[n]);
  fill_cuts_.parallelFor(0, n, [&](std::size_t a) {
    std::size_t k = offsets_[a];
    visit(a, [&](int b) { indices_[k++] = b; });
    // Sorted neighbours make every sum independent of the cell layout (determinism).
    std::sort(indices_.begin() + offsets_[a], indices_.begin() + offsets_[a + 1]);
  });
  if (indices_.size() > std::numeric_limits<std::uint32_t>::max())
    throw std::length_error("NeighbourList: more than 2^32 pair slots");
  // Mirrors for plane strain only, where the momentum loop evaluates each pair once; in 3D it takes
  // whole rows (SphEquations::forcesOf), and the 4 bytes a slot are not spent.
  mirror_.resize(dims == 2 ? indices_.size() : 0);
  std::atomic<bool> asymmetric{false};
  if (dims == 2) mirror_cuts_.parallelFor(0, n, [&](std::size_t a) {
    for (std::size_t s = offsets_[a]; s < offsets_[a + 1]; ++s) {
      const std::size_t b = static_cast<std::size_t>(indices_[s]);
      const auto row_b = indices_.begin() + offsets_[b];
      const auto end_b = indices_.begin() + offsets_[b + 1];
      const auto at = std::lower_bound(row_b, end_b, static_cast<int>(a));
      // The search radius test is symmetric (the minimum image is antisymmetric, bit for bit).
      if (at == end_b || *at != static_cast<int>(a)) asymmetric = true;
      else mirror_[s] = static_cast<std::uint32_t>(at - indices_.begin());
    }
  });
  if (asymmetric) throw std::logic_error("NeighbourList: a pair found from one side only");
  built_positions_ = positions;
  ++rebuilds_;
}

}  // namespace landslide
