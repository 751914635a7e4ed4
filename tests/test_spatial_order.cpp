// Morton numbering of generated samples: a true renumbering (every sphere once, all its
// properties moved with it), deterministic, and it brings neighbours close in memory.
#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>

#include "creepdem/particles/spatial_order.hpp"
#include "creepdem/protocol/random.hpp"

namespace creepdem {
namespace {

Particles random_spheres(std::size_t count, const Box& box, std::uint64_t seed) {
  Random random(seed);
  Particles p;
  for (std::size_t n = 0; n < count; ++n) {
    Vec3 centre;
    for (int a = 0; a < 3; ++a) centre[a] = random.uniform(box.lower[a], box.upper[a]);
    p.add_sphere(centre, random.uniform(0.5e-3, 1e-3), 2650.0);
    p.velocity.back() = {static_cast<double>(n), 0.0, 0.0};  // a tag to follow each sphere
  }
  return p;
}

// Mean |i - j| over pairs closer than `reach`: how far apart in memory neighbours are.
double mean_index_gap(const Particles& p, double reach) {
  double gap = 0.0;
  long pairs = 0;
  for (std::size_t i = 0; i < p.size(); ++i)
    for (std::size_t j = i + 1; j < p.size(); ++j)
      if (norm(p.position[j] - p.position[i]) < reach) {
        gap += static_cast<double>(j - i);
        ++pairs;
      }
  return gap / static_cast<double>(pairs);
}

TEST(SpatialOrder, MortonRenumberingIsAPermutationThatKeepsNeighboursClose) {
  const Box box{{0, 0, 0}, {0.02, 0.02, 0.04}};
  Particles p = random_spheres(2000, box, 3);
  const Particles before = p;
  const std::vector<std::uint32_t> order = morton_order(p, box, 2e-3);
  EXPECT_EQ(order, morton_order(before, box, 2e-3));  // deterministic
  std::vector<std::uint32_t> sorted = order;
  std::sort(sorted.begin(), sorted.end());
  std::vector<std::uint32_t> identity(p.size());
  std::iota(identity.begin(), identity.end(), 0u);
  ASSERT_EQ(sorted, identity);  // every sphere exactly once

  renumber(p, order);
  for (std::size_t n = 0; n < p.size(); ++n) {  // each sphere moved whole
    const std::uint32_t old_index = order[n];
    EXPECT_EQ(p.velocity[n].x, static_cast<double>(old_index));
    EXPECT_EQ(p.position[n], before.position[old_index]);
    EXPECT_EQ(p.radius[n], before.radius[old_index]);
    EXPECT_EQ(p.mass[n], before.mass[old_index]);
    EXPECT_EQ(p.inverse_inertia[n], before.inverse_inertia[old_index]);
  }
  // Random placement puts neighbours ~N/3 apart in index; along the curve most neighbours
  // share or adjoin a cell, a few dozen apart. 10x closer is a loose floor for 2000 spheres.
  const double random_gap = mean_index_gap(before, 2e-3), curve_gap = mean_index_gap(p, 2e-3);
  EXPECT_GT(random_gap, 500.0);
  EXPECT_LT(curve_gap, random_gap / 10.0) << random_gap << " -> " << curve_gap;
}

}  // namespace
}  // namespace creepdem
