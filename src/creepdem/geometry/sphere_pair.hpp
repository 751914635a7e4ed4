#pragma once
// Two spheres' contact geometry, written once for every reader outside the force loop (which
// computes the same, component by component, in its lanes): the branch from the first centre
// to the second, its length and the overlap, positive where they touch.
#include "creepdem/geometry/vec3.hpp"

namespace creepdem {

struct SpherePair {
  Vec3 branch;      // m, from the first centre to the second
  double distance;  // m, |branch|
  double overlap;   // m, r_first + r_second - distance
};

inline SpherePair sphere_pair(const Vec3& first, double first_radius, const Vec3& second, double second_radius) {
  const Vec3 branch = second - first;
  const double distance = norm(branch);
  return {branch, distance, first_radius + second_radius - distance};
}

}  // namespace creepdem
