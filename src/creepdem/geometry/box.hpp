#pragma once
// An axis-aligned box: the inner faces of the six walls.
#include "creepdem/geometry/vec3.hpp"

namespace creepdem {

struct Box {
  Vec3 lower;  // wall positions x_min, y_min, z_min (m)
  Vec3 upper;  // wall positions x_max, y_max, z_max (m)

  double length(int axis) const { return upper[axis] - lower[axis]; }
  double volume() const { return length(0) * length(1) * length(2); }
  // Area of the face normal to `axis` (m^2).
  double face_area(int axis) const { return length((axis + 1) % 3) * length((axis + 2) % 3); }
};

}  // namespace creepdem
