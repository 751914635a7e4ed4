#pragma once
// Per wall, the spheres that can touch it before the next rebuild: those within one skin of
// it. The sphere-wall loop visits only these (a few hundred of the 3421 spheres of the paper's
// sample, nearly all in contact) instead of testing every sphere against all six walls.
#include <array>
#include <cstdint>
#include <vector>

#include "creepdem/geometry/box.hpp"
#include "creepdem/particles/particles.hpp"
#include "creepdem/walls/walls.hpp"

namespace creepdem {

class WallNeighbours {
 public:
  // Lists, per wall and in ascending sphere index, every sphere whose surface is within `skin`
  // of the wall, and remembers where the walls were. Valid while each sphere has moved less
  // than skin/2 (the neighbour list's rebuild rule) and each wall less than skin/2.
  void build(const Particles& particles, const Box& box, double skin);

  // True once a wall has moved by more than half the skin since the last build.
  bool walls_moved(const Box& box) const;

  const std::vector<std::uint32_t>& spheres_near(int wall) const { return near_[static_cast<std::size_t>(wall)]; }
  std::size_t memory_bytes() const;

 private:
  std::array<std::vector<std::uint32_t>, wall_count> near_;
  Box reference_box_;
  double half_skin_ = -1.0;  // negative until the first build
};

}  // namespace creepdem
