#pragma once
// The neighbour list against a search over every pair: what a list must hold, found without it.
#include <cstdint>
#include <set>
#include <utility>

#include "creepdem/simulation/system.hpp"

namespace creepdem::testing {

using PairSet = std::set<std::pair<std::uint32_t, std::uint32_t>>;

// The list's pairs as (first, partner).
inline PairSet listed_pairs(const System& s) {
  PairSet listed;
  for (std::size_t k = 0; k < s.neighbours.pair_count(); ++k)
    listed.insert({s.neighbours.first()[k], s.neighbours.partner()[k]});
  return listed;
}

// Every pair i < j whose branch, made shortest over the images by `shortest`, is shorter than
// r_i + r_j + gap.
template <class Shortest>
PairSet pairs_within(const Particles& p, double gap, Shortest shortest) {
  PairSet found;
  for (std::uint32_t i = 0; i < p.size(); ++i)
    for (std::uint32_t j = i + 1; j < p.size(); ++j)
      if (norm(shortest(p.position[j] - p.position[i])) < p.radius[i] + p.radius[j] + gap) found.insert({i, j});
  return found;
}

}  // namespace creepdem::testing
