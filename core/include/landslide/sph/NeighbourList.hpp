#pragma once
// Cell-linked-list neighbour search with a Verlet skin, stored as compressed rows.
// Rebuilt only once some particle has moved more than half the skin since the last build,
// so quasi-static stages do not pay for a rebuild every step.
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "landslide/BalancedPartition.hpp"
#include "landslide/Domain.hpp"
#include "landslide/Types.hpp"

namespace landslide {

class NeighbourList {
 public:
  NeighbourList(const Domain& domain, double cutoff, double skin);

  // Rebuilds if needed; returns true when it rebuilt.
  bool update(const std::vector<Vec3>& positions);
  void build(const std::vector<Vec3>& positions);

  // Candidates within cutoff + skin of particle a (excluding a itself).
  std::span<const int> of(std::size_t a) const {
    return {indices_.data() + offsets_[a], indices_.data() + offsets_[a + 1]};
  }
  // Slot of particle a's first candidate in the flat list: per-pair data of a lives at
  // [rowStart(a), rowStart(a + 1)), in the order of of(a).
  std::size_t rowStart(std::size_t a) const { return offsets_[a]; }
  std::size_t pairSlots() const { return indices_.size(); }
  // The slot of the same pair seen from the other side: where `slot` in a's row holds b, mirror(slot)
  // is the slot in b's row that holds a (the list is symmetric). A pair loop that evaluates each pair
  // once writes its result for b there. Plane-strain lists only (empty in 3D).
  std::size_t mirror(std::size_t slot) const { return mirror_[slot]; }
  // The first slot of a's row whose candidate has a larger index than a (rows are sorted).
  std::size_t firstAbove(std::size_t a) const;
  std::size_t rebuildCount() const { return rebuilds_; }
  double cutoff() const { return cutoff_; }

 private:
  bool needsRebuild(const std::vector<Vec3>& positions) const;

  Domain domain_;
  double cutoff_;
  double skin_;
  std::vector<std::size_t> offsets_;
  std::vector<int> indices_;
  std::vector<std::uint32_t> mirror_;
  // The build's loops split between the threads by what each learned (walls and soil cost differently).
  BalancedPartition count_cuts_, fill_cuts_, mirror_cuts_;
  std::vector<Vec3> built_positions_;
  std::size_t rebuilds_ = 0;
};

}  // namespace landslide
