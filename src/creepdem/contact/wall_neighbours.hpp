#pragma once
// Per wall, the spheres that can touch it before the next rebuild: those within one skin of
// it. The sphere-wall loop visits only these (a few hundred of the 3421 spheres of the paper's
// sample, nearly all in contact) instead of testing every sphere against all six walls. Their
// contact histories lie beside them, as the pairs' lie beside the neighbour list: a sweep over
// a wall's spheres streams its histories, where one history per sphere and wall (six per
// sphere, most never used) was a scattered write per listed sphere, and 288 bytes a sphere.
#include <array>
#include <cstdint>
#include <optional>
#include <vector>

#include "creepdem/geometry/box.hpp"
#include "creepdem/laws/contact_state.hpp"
#include "creepdem/particles/particles.hpp"
#include "creepdem/walls/walls.hpp"

namespace creepdem {

class WallNeighbours {
 public:
  // Lists, per wall and in ascending sphere index, every sphere whose surface is within `skin`
  // of the wall, and remembers where the walls were. Valid while each sphere has moved less
  // than skin/2 (the neighbour list's rebuild rule) and each wall less than skin/2. A sphere
  // listed at the last build keeps its history; one new to a list starts with none (it was
  // more than a skin from the wall, so apart).
  void build(const Particles& particles, const Box& box, double skin);

  // True once a wall has moved by more than half the skin since the last build.
  bool walls_moved(const Box& box) const;

  const std::vector<std::uint32_t>& spheres_near(int wall) const { return near_[static_cast<std::size_t>(wall)]; }

  // The contact histories with `wall`: entry n is that of sphere spheres_near(wall)[n].
  std::vector<ContactState>& states_near(int wall) { return state_[static_cast<std::size_t>(wall)]; }
  const std::vector<ContactState>& states_near(int wall) const { return state_[static_cast<std::size_t>(wall)]; }

  // The rolling law's moments on the spheres (N m), entry n that of sphere spheres_near(wall)[n];
  // empty unless keep_rolling_moments(true).
  std::vector<Vec3>& rolling_near(int wall) { return rolling_[static_cast<std::size_t>(wall)]; }
  const std::vector<Vec3>& rolling_near(int wall) const { return rolling_[static_cast<std::size_t>(wall)]; }
  // Starts (zero for every listed sphere) or drops the rolling moments; nothing if already so.
  void keep_rolling_moments(bool keep);

  // Sphere `sphere`'s history with `wall`, or nullptr if the sphere is not listed near it
  // (then it does not touch the wall, while the lists are valid).
  const ContactState* state_of(int wall, std::uint32_t sphere) const;
  // Its rolling moment (N m), zero where it has none.
  Vec3 rolling_moment_of(int wall, std::uint32_t sphere) const;

  // Drops the lists and their histories (after the spheres are renumbered, say): the next
  // build starts every sphere-wall contact afresh.
  void clear();

  std::size_t memory_bytes() const;

 private:
  // Where `sphere` lies in the wall's list, if it is listed.
  std::optional<std::size_t> slot_of(int wall, std::uint32_t sphere) const;

  std::array<std::vector<std::uint32_t>, wall_count> near_;
  std::array<std::vector<ContactState>, wall_count> state_;
  // The last build's lists and histories, while the next build carries them over.
  std::array<std::vector<std::uint32_t>, wall_count> old_near_;
  std::array<std::vector<ContactState>, wall_count> old_state_;
  std::array<std::vector<Vec3>, wall_count> rolling_, old_rolling_;
  bool keep_rolling_ = false;
  Box reference_box_;
  double half_skin_ = -1.0;  // negative until the first build
};

}  // namespace creepdem
