// The DEM broad phase against the brute-force list of every pair whose bounding spheres come within the
// skin, for slices whose thickness gives one to several cells in z, periodic and not. A slice two cells
// thick and not periodic (a channel between side walls) once lost every pair across its two cells.
#include <gtest/gtest.h>

#include <random>
#include <set>
#include <utility>

#include "landslide/dem/BroadPhase.hpp"

using namespace landslide;
using namespace landslide::dem;

namespace {
void expectAllPairs(double thickness, bool periodic) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  DemParticles p;
  const double r = 0.005;
  for (int i = 0; i < 400; ++i)
    p.add(SuperQuadric::sphere(r * (0.8 + 0.4 * u(rng))), 2500, Vec3(0.1 * u(rng), 0.1 * u(rng), thickness * u(rng)));
  Domain domain;
  domain.dimension = 3;
  domain.periodic_z = periodic;
  domain.width = thickness;
  const double skin = 0.3 * r;
  std::set<std::pair<std::uint32_t, std::uint32_t>> expected;
  for (std::uint32_t i = 0; i < p.size(); ++i)
    for (std::uint32_t j = i + 1; j < p.size(); ++j) {
      const double reach = p.shape[i].boundingRadius() + skin + p.shape[j].boundingRadius();
      if (domain.separation(p.position[j], p.position[i]).squaredNorm() < reach * reach) expected.insert({i, j});
    }
  BroadPhase bp;
  std::vector<std::pair<std::uint32_t, std::uint32_t>> pairs;
  bp.candidatePairs(p, domain, pairs, skin);
  const std::set<std::pair<std::uint32_t, std::uint32_t>> found(pairs.begin(), pairs.end());
  EXPECT_EQ(found.size(), pairs.size()) << "a pair listed twice";
  EXPECT_EQ(found, expected) << "thickness " << thickness << (periodic ? ", periodic" : ", walls");
  EXPECT_GT(expected.size(), 100u);
}
}  // namespace

TEST(BroadPhase, FindsEveryPairWithinTheSkinForAnySliceThickness) {
  // The cell is a bounding diameter plus the skin, about 0.0135 m: 1, 2, 3 and 7 cells across.
  for (double thickness : {0.01, 0.02, 0.04, 0.1})
    for (bool periodic : {false, true}) expectAllPairs(thickness, periodic);
}
