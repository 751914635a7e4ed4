#pragma once
// Six axis-aligned planar walls bounding the sample, and the loads the spheres put on them.
#include <array>

#include "creepdem/geometry/box.hpp"

namespace creepdem {

// Wall w = 2*axis + side: side 0 is the wall at box.lower[axis], side 1 at box.upper[axis].
inline constexpr int wall_count = 6;
constexpr int wall_index(int axis, int side) { return 2 * axis + side; }

struct WallLoads {
  std::array<double, wall_count> normal_force{};   // N, sum of sphere contact forces on the wall
  std::array<double, wall_count> stiffness{};      // N/m, sum of contact normal stiffness
  std::array<int, wall_count> contact_count{};

  void clear() { *this = WallLoads{}; }
};

// A sphere against one wall: where the wall is, whether they touch, and which way.
struct WallContact {
  double gap;             // m, from the centre to the wall plane (the lever to the contact point)
  double normal_overlap;  // m, radius - gap; in contact when > 0
  Vec3 unit_normal;       // from the sphere towards the wall
};

inline WallContact wall_contact(const Box& box, const Vec3& centre, double radius, int axis, int side) {
  WallContact c{side == 0 ? centre[axis] - box.lower[axis] : box.upper[axis] - centre[axis], 0.0, {}};
  c.normal_overlap = radius - c.gap;
  c.unit_normal[axis] = side == 0 ? -1.0 : 1.0;
  return c;
}

struct Walls {
  Box box;
  std::array<double, wall_count> velocity{};  // m/s along the wall's axis, in coordinates (not inward)
  WallLoads loads;
  bool enabled = true;  // off: spheres fly free (for tests of the bare contact model)

  // Mean normal stress on the pair of walls normal to `axis` (Pa, compression positive).
  double stress(int axis) const {
    return 0.5 * (loads.normal_force[wall_index(axis, 0)] + loads.normal_force[wall_index(axis, 1)]) /
           box.face_area(axis);
  }

  // Sets both walls of a pair moving towards each other at `inward_speed` (negative: apart).
  void set_inward_speed(int axis, double inward_speed) {
    velocity[wall_index(axis, 0)] = inward_speed;
    velocity[wall_index(axis, 1)] = -inward_speed;
  }

  void move(double time_step) {
    for (int axis = 0; axis < 3; ++axis) {
      box.lower[axis] += velocity[wall_index(axis, 0)] * time_step;
      box.upper[axis] += velocity[wall_index(axis, 1)] * time_step;
    }
  }
};

}  // namespace creepdem
