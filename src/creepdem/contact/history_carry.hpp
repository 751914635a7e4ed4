#pragma once
// Contact histories carried over a list rebuild. A list keys each history by the partner it
// joins (a sphere, ascending within a row or a wall's list); the old and the new keys are both
// sorted, so one merge finds the partners that stayed. The neighbour list carries its pairs'
// histories this way row by row, WallNeighbours its sphere-wall histories wall by wall, and each
// its rolling moments alike.
#include <cstdint>
#include <span>

#include "creepdem/laws/contact_state.hpp"

namespace creepdem {

// states[n] = old_states[m] wherever keys[n] == old_keys[m]; the other states are left as they
// are (the caller starts them empty: a partner new to the list has no history). State: a
// ContactState, or a rolling moment (Vec3).
template <typename State>
void carry_histories(std::span<const std::uint32_t> old_keys, std::span<const State> old_states,
                     std::span<const std::uint32_t> keys, std::span<State> states) {
  std::size_t old = 0;
  for (std::size_t n = 0; n < keys.size() && old < old_keys.size(); ++n) {
    while (old < old_keys.size() && old_keys[old] < keys[n]) ++old;
    if (old < old_keys.size() && old_keys[old] == keys[n]) states[n] = old_states[old];
  }
}

}  // namespace creepdem
