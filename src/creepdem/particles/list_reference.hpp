#pragma once
// Where the spheres were, and how large, when the neighbour lists were built, and the rule
// that says when the lists no longer hold: read by the drift (integrate) and kept by the lists.
#include <algorithm>
#include <cstddef>

#include "creepdem/geometry/vec3.hpp"

namespace creepdem {

// Where a list was built, for its rebuild rule: a sphere that has moved, or grown, by more
// than half the skin since then may meet a sphere the list does not pair it with.
struct ListReference {
  const Vec3* position;  // m, per sphere
  const double* radius;  // m, per sphere
  double half_skin;      // m

  // Two spheres can close their gap by at most the sum of their moves and growths.
  bool broken_by(std::size_t i, const Vec3& position_now, double radius_now) const {
    const double moved = norm(position_now - position[i]);
    const double grown = radius_now - radius[i];
    return moved + std::max(grown, 0.0) > half_skin;
  }
};

}  // namespace creepdem
