#include "creepdem/contact/wall_neighbours.hpp"

#include <cmath>

#include "creepdem/simulation/memory.hpp"

namespace creepdem {

void WallNeighbours::build(const Particles& particles, const Box& box, double skin) {
  for (auto& list : near_) list.clear();
  for (std::size_t i = 0; i < particles.size(); ++i) {
    const double reach = particles.radius[i] + skin;
    for (int axis = 0; axis < 3; ++axis) {
      // The gap measured as wall_contact measures it, so "touching" always implies "listed".
      if (wall_contact(box, particles.position[i], reach, axis, 0).normal_overlap > 0.0)
        near_[static_cast<std::size_t>(wall_index(axis, 0))].push_back(static_cast<std::uint32_t>(i));
      if (wall_contact(box, particles.position[i], reach, axis, 1).normal_overlap > 0.0)
        near_[static_cast<std::size_t>(wall_index(axis, 1))].push_back(static_cast<std::uint32_t>(i));
    }
  }
  reference_box_ = box;
  half_skin_ = 0.5 * skin;
}

bool WallNeighbours::walls_moved(const Box& box) const {
  if (half_skin_ < 0.0) return true;
  for (int axis = 0; axis < 3; ++axis)
    if (std::abs(box.lower[axis] - reference_box_.lower[axis]) > half_skin_ ||
        std::abs(box.upper[axis] - reference_box_.upper[axis]) > half_skin_)
      return true;
  return false;
}

std::size_t WallNeighbours::memory_bytes() const {
  std::size_t bytes = 0;
  for (const auto& list : near_) bytes += capacity_bytes(list);
  return bytes;
}

}  // namespace creepdem
