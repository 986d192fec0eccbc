#pragma once
// Broad phase: a cell grid over the particles' bounding spheres (cell = the largest bounding
// diameter), periodic in z when asked. Returns the candidate pairs (i < j) whose bounding spheres
// overlap (or come within `skin` of it, for a Verlet list), sorted, so everything downstream is
// deterministic for any thread count.
#include <cstdint>
#include <utility>
#include <vector>

#include "landslide/Domain.hpp"
#include "landslide/dem/DemParticles.hpp"

namespace landslide::dem {

class BroadPhase {
 public:
  void candidatePairs(const DemParticles& p, const Domain& domain,
                      std::vector<std::pair<std::uint32_t, std::uint32_t>>& pairs, double skin = 0.0);

 private:
  std::vector<std::uint32_t> cell_start_, cell_items_;
  std::vector<std::vector<std::uint32_t>> per_particle_;
};

}  // namespace landslide::dem
