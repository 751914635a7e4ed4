#pragma once
// Two spheres' contact geometry, written once for the pair loop's lanes, the outputs and the
// measurements: the branch from the first centre to the second, its length, the unit normal
// and the overlap, positive where they touch. Always inlined, so that the lanes' vector clones
// compile it at their own width.
#include "creepdem/geometry/periodic_cell.hpp"
#include "creepdem/geometry/vec3.hpp"

namespace creepdem {

struct SpherePair {
  Vec3 branch;       // m, from the first centre to the second
  double distance;   // m, |branch|
  Vec3 unit_normal;  // first to second: branch / |branch|, as branch times 1/|branch|
  double overlap;    // m, (r_first + r_second) - distance
};

[[gnu::always_inline]] inline SpherePair sphere_pair_of_branch(const Vec3& branch, double first_radius,
                                                                double second_radius) {
  const double distance = norm(branch);
  return {branch, distance, branch * (1.0 / distance), (first_radius + second_radius) - distance};
}

[[gnu::always_inline]] inline SpherePair sphere_pair(const Vec3& first, double first_radius, const Vec3& second,
                                                      double second_radius) {
  return sphere_pair_of_branch(second - first, first_radius, second_radius);
}

// The same between the first sphere and the nearest image of the second in `cell`.
[[gnu::always_inline]] inline SpherePair sphere_pair_in(const PeriodicCell& cell, const Vec3& first,
                                                         double first_radius, const Vec3& second,
                                                         double second_radius) {
  return sphere_pair_of_branch(cell.nearest(second - first), first_radius, second_radius);
}

// The pair loop's contact test, on squares (no square root): a NaN branch counts as touching,
// so that a blow-up reaches the force law and the stop checks rather than vanishing. The
// AVX-512 test of eight pairs (contact/pair_notes.cpp) is the same comparison, unordered.
[[gnu::always_inline]] inline bool spheres_touch(double branch_squared, double radius_sum) {
  return !(branch_squared >= radius_sum * radius_sum);
}

// Whether a centre lies within `reach` of another (neighbour lists, generation); NaN is not.
[[gnu::always_inline]] inline bool within_reach(double distance_squared, double reach) {
  return distance_squared < reach * reach;
}

// R* = r1 r2 / (r1 + r2) of two spheres (m): the radius of the sphere that, pressed on a flat,
// touches as they do (Hertz).
[[gnu::always_inline]] inline double reduced_radius_of(double first_radius, double second_radius) {
  return first_radius * second_radius / (first_radius + second_radius);
}

// Both lever arms end at the same contact point, mid-way through the overlap (m).
struct ContactLevers {
  double first, second;
};

[[gnu::always_inline]] inline ContactLevers contact_levers(double first_radius, double second_radius,
                                                            double overlap) {
  return {first_radius - 0.5 * overlap, second_radius - 0.5 * overlap};
}

}  // namespace creepdem
