#include "creepdem/contact/wall_neighbours.hpp"

#include <algorithm>
#include <cmath>

#include "creepdem/contact/history_carry.hpp"
#include "creepdem/platform/memory.hpp"

namespace creepdem {

void WallNeighbours::build(const Particles& particles, const Box& box, double skin) {
  std::swap(near_, old_near_);
  std::swap(state_, old_state_);
  std::swap(rolling_, old_rolling_);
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
  for (std::size_t w = 0; w < near_.size(); ++w) {  // a sphere listed last time keeps its history
    state_[w].assign(near_[w].size(), ContactState{});
    carry_histories<ContactState>(old_near_[w], old_state_[w], near_[w], state_[w]);
    rolling_[w].assign(keep_rolling_ ? near_[w].size() : 0, Vec3{});
    if (keep_rolling_ && old_rolling_[w].size() == old_near_[w].size())
      carry_histories<Vec3>(old_near_[w], old_rolling_[w], near_[w], rolling_[w]);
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

std::optional<std::size_t> WallNeighbours::slot_of(int wall, std::uint32_t sphere) const {
  const auto& near = near_[static_cast<std::size_t>(wall)];
  const auto it = std::lower_bound(near.begin(), near.end(), sphere);
  if (it == near.end() || *it != sphere) return std::nullopt;
  return static_cast<std::size_t>(it - near.begin());
}

const ContactState* WallNeighbours::state_of(int wall, std::uint32_t sphere) const {
  const auto slot = slot_of(wall, sphere);
  return slot ? &state_[static_cast<std::size_t>(wall)][*slot] : nullptr;
}

Vec3 WallNeighbours::rolling_moment_of(int wall, std::uint32_t sphere) const {
  const auto w = static_cast<std::size_t>(wall);
  const auto slot = rolling_[w].size() == near_[w].size() ? slot_of(wall, sphere) : std::nullopt;
  return slot ? rolling_[w][*slot] : Vec3{};
}

void WallNeighbours::keep_rolling_moments(bool keep) {
  bool sized = true;
  for (std::size_t w = 0; w < near_.size(); ++w) sized = sized && rolling_[w].size() == near_[w].size();
  if (keep == keep_rolling_ && (!keep || sized)) return;
  keep_rolling_ = keep;
  for (std::size_t w = 0; w < near_.size(); ++w) rolling_[w].assign(keep ? near_[w].size() : 0, Vec3{});
}

void WallNeighbours::clear() {
  const bool keep = keep_rolling_;
  *this = WallNeighbours{};
  keep_rolling_ = keep;
}

std::size_t WallNeighbours::memory_bytes() const {
  std::size_t bytes = 0;
  for (std::size_t w = 0; w < near_.size(); ++w)
    bytes += capacity_bytes(near_[w]) + capacity_bytes(state_[w]) + capacity_bytes(old_near_[w]) +
             capacity_bytes(old_state_[w]) + capacity_bytes(rolling_[w]) + capacity_bytes(old_rolling_[w]);
  return bytes;
}

}  // namespace creepdem
