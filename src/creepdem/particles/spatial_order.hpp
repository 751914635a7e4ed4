#pragma once
// Numbering spheres so that neighbours in space are neighbours in memory: the force loop then
// finds a sphere's partners in cache lines it has just read, instead of anywhere in the arrays.
#include <cstdint>
#include <vector>

#include "creepdem/geometry/box.hpp"
#include "creepdem/particles/particles.hpp"

namespace creepdem {

// The order that visits cells of side `cell` (m) of `box` along a Morton (Z-order) curve,
// spheres within a cell by their present index: order[new_index] = old_index. Deterministic.
std::vector<std::uint32_t> morton_order(const Particles& particles, const Box& box, double cell);

// Renumbers every per-sphere array: sphere order[n] becomes sphere n. Contact histories are
// keyed by sphere index, so renumber before contacts exist (or start them afresh).
void renumber(Particles& particles, const std::vector<std::uint32_t>& order);

// The same permutation applied to one more per-sphere array.
template <typename T>
std::vector<T> permuted(const std::vector<T>& values, const std::vector<std::uint32_t>& order) {
  std::vector<T> out;
  out.reserve(order.size());
  for (const std::uint32_t old_index : order) out.push_back(values[old_index]);
  return out;
}

}  // namespace creepdem
