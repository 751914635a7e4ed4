// The Verlet list with its cell grid finds exactly the contacts an O(N^2) search finds, through
// many rebuilds, and carries each contact's history across rebuilds.
#include <gtest/gtest.h>

#include <set>
#include <utility>

#include "creepdem/contact/neighbour_list.hpp"
#include "helpers.hpp"

namespace creepdem {
namespace {

using PairSet = std::set<std::pair<std::uint32_t, std::uint32_t>>;

PairSet brute_force_contacts(const Particles& p) {
  PairSet pairs;
  for (std::uint32_t i = 0; i < p.size(); ++i)
    for (std::uint32_t j = i + 1; j < p.size(); ++j)
      if (norm(p.position[j] - p.position[i]) < p.radius[i] + p.radius[j]) pairs.insert({i, j});
  return pairs;
}

PairSet listed_contacts(const NeighbourList& list, const Particles& p) {
  PairSet pairs;
  for (std::uint32_t i = 0; i < p.size(); ++i)
    for (std::uint32_t k = list.row_start()[i]; k < list.row_start()[i + 1]; ++k) {
      const std::uint32_t j = list.partner()[k];
      if (norm(p.position[j] - p.position[i]) < p.radius[i] + p.radius[j]) pairs.insert({i, j});
    }
  return pairs;
}

// The pair loop takes each pair's first sphere from first(): it must name the row holding the
// pair, for every pair and after every rebuild. Returns the first pair where it does not, or -1.
long first_mismatch(const NeighbourList& list, std::size_t spheres) {
  if (list.first().size() != list.pair_count()) return 0;
  for (std::uint32_t i = 0; i < spheres; ++i)
    for (std::uint32_t k = list.row_start()[i]; k < list.row_start()[i + 1]; ++k)
      if (list.first()[k] != i) return k;
  return -1;
}

// A dense random assembly with overlaps, jiggled by random walks.
class NeighbourListTest : public ::testing::TestWithParam<std::uint64_t> {};

TEST_P(NeighbourListTest, SameContactsAsBruteForceAcrossRebuilds) {
  Random random(GetParam());
  Particles p;
  const double side = 0.015;
  for (int i = 0; i < 800; ++i)
    p.add_sphere({random.uniform(0, side), random.uniform(0, side), random.uniform(0, side)},
                 random.uniform(0.5e-3, 1.0e-3), testing::density);
  NeighbourList list(1e-4);
  list.build(p);
  int rebuilds = 0;
  for (int step = 0; step < 300; ++step) {
    for (auto& x : p.position) x += Vec3{random.uniform(-1, 1), random.uniform(-1, 1), random.uniform(-1, 1)} * 1e-5;
    if (list.needs_rebuild(p)) {
      list.build(p);
      ++rebuilds;
    }
    ASSERT_EQ(listed_contacts(list, p), brute_force_contacts(p)) << "step " << step;
    ASSERT_EQ(first_mismatch(list, p.size()), -1) << "step " << step;
  }
  EXPECT_GT(rebuilds, 20);  // the check ran across many rebuilds
}

INSTANTIATE_TEST_SUITE_P(Seeds, NeighbourListTest, ::testing::Values(1u, 2u, 3u));

TEST(NeighbourList, HistorySurvivesRebuilds) {
  Random random(5);
  Particles p;
  for (int i = 0; i < 400; ++i)
    p.add_sphere({random.uniform(0, 0.01), random.uniform(0, 0.01), random.uniform(0, 0.01)}, 0.8e-3, testing::density);
  NeighbourList list(1e-4);
  list.build(p);
  // Tag every listed pair with a code of its indices.
  auto code = [](std::uint32_t i, std::uint32_t j) { return 1e4 * i + j; };
  for (std::uint32_t i = 0; i < p.size(); ++i)
    for (std::uint32_t k = list.row_start()[i]; k < list.row_start()[i + 1]; ++k)
      list.state()[k].accumulated_slip = code(i, list.partner()[k]);
  const std::size_t tagged = list.pair_count();
  for (int round = 0; round < 10; ++round) {
    // Small moves keep pairs within reach; a forced rebuild reorders nothing it should not.
    for (auto& x : p.position) x += Vec3{random.uniform(-1, 1), random.uniform(-1, 1), random.uniform(-1, 1)} * 1e-6;
    list.build(p);
  }
  std::size_t kept = 0;
  for (std::uint32_t i = 0; i < p.size(); ++i)
    for (std::uint32_t k = list.row_start()[i]; k < list.row_start()[i + 1]; ++k) {
      const double tag = list.state()[k].accumulated_slip;
      if (tag != 0.0) {
        EXPECT_EQ(tag, code(i, list.partner()[k]));
        ++kept;
      }
    }
  EXPECT_GT(kept, tagged * 9 / 10);  // nearly every pair is still listed, and kept its own history
}

}  // namespace
}  // namespace creepdem
