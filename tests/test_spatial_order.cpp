// Morton numbering of generated samples and of spheres read from files: a true renumbering
// (every sphere once, all its properties moved with it), deterministic, and it brings
// neighbours close in memory.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <numeric>
#include <sstream>
#include <unistd.h>

#include "creepdem/io/scenario.hpp"
#include "creepdem/particles/spatial_order.hpp"
#include "creepdem/protocol/random.hpp"
#include "creepdem/protocol/run.hpp"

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

// A sphere file listing a lattice of spheres 1.98 mm apart, of radii 0.96-1 mm (some pairs
// overlap, some do not), inside walls near the outer ones, in random order, read with `numbering`.
System system_from_shuffled_lattice(const std::string& numbering, const std::filesystem::path& dir) {
  std::vector<Vec3> centres;
  for (int a = 0; a < 8; ++a)
    for (int b = 0; b < 8; ++b)
      for (int c = 0; c < 12; ++c) centres.push_back(Vec3{1.0 * a, 1.0 * b, 1.0 * c} * 1.98e-3 + Vec3{1e-3, 1e-3, 1e-3});
  Random random(11);
  for (std::size_t n = centres.size() - 1; n > 0; --n)  // Fisher-Yates
    std::swap(centres[n], centres[static_cast<std::size_t>(random.uniform() * static_cast<double>(n + 1))]);
  std::filesystem::create_directories(dir);
  {
    std::ofstream file(dir / "lattice.csv");
    file << "# box 0 " << 7 * 1.98e-3 + 2e-3 << " 0 " << 7 * 1.98e-3 + 2e-3 << " 0 " << 11 * 1.98e-3 + 2e-3 << "\n";
    file.precision(17);
    for (const Vec3& x : centres) file << x.x << "," << x.y << "," << x.z << "," << random.uniform(0.96e-3, 1e-3) << "\n";
  }
  const io::Scenario scenario = io::parse_scenario(
      "[sample]\nsource = \"file\"\nfile = \"lattice.csv\"\nnumbering = \"" + numbering + "\"\n", "test", dir);
  std::ostringstream log;
  return make_system(scenario, log);
}

TEST(SpatialOrder, SpheresReadFromAFileAreRenumberedAlongTheCurveUnlessAskedNot) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("creepdem_numbering_" + std::to_string(getpid()));
  System kept = system_from_shuffled_lattice("file", dir), renumbered = system_from_shuffled_lattice("spatial", dir);
  std::filesystem::remove_all(dir);
  ASSERT_EQ(kept.particles.size(), 768u);
  ASSERT_EQ(renumbered.particles.size(), 768u);
  // Renumbered: already in the curve's order (a stable sort leaves it as it is), and the same
  // spheres; kept: in the file's random order, which the curve would reorder. Cells one
  // largest diameter wide, as for generated samples.
  const Box& box = renumbered.walls.box;
  const auto& radii = kept.particles.radius;
  const double cell = 2.0 * *std::max_element(radii.begin(), radii.end());
  std::vector<std::uint32_t> identity(768);
  std::iota(identity.begin(), identity.end(), 0u);
  EXPECT_EQ(morton_order(renumbered.particles, box, cell), identity);
  const std::vector<std::uint32_t> order = morton_order(kept.particles, box, cell);
  ASSERT_NE(order, identity);
  EXPECT_EQ(permuted(kept.particles.position, order), renumbered.particles.position);
  EXPECT_LT(mean_index_gap(renumbered.particles, 2.1e-3), mean_index_gap(kept.particles, 2.1e-3) / 5.0);

  // The same physics either way: the overlapping lattice pushes itself apart against the walls
  // for 300 steps (spheres move by up to ~8e-5 m). Only the order of each sphere's force sums
  // differs, by an ulp or so a step, which grew to 1.3e-13 m here; a sphere moved with another's
  // data would be off by the overlaps' scale (1e-5 m). 1e-9 m (a millionth of a diameter) sits
  // four orders from each.
  const std::vector<Vec3> start = renumbered.particles.position;
  for (int step = 0; step < 300; ++step) {
    kept.step();
    renumbered.step();
  }
  const std::vector<Vec3> kept_in_curve_order = permuted(kept.particles.position, order);
  double largest_gap = 0.0, largest_move = 0.0;
  for (std::size_t n = 0; n < 768; ++n) {
    largest_gap = std::max(largest_gap, norm(kept_in_curve_order[n] - renumbered.particles.position[n]));
    largest_move = std::max(largest_move, norm(renumbered.particles.position[n] - start[n]));
  }
  EXPECT_GT(largest_move, 1e-7);  // the lattice did move: the comparison is not of a still sample
  EXPECT_LT(largest_gap, 1e-9);
}

}  // namespace
}  // namespace creepdem
