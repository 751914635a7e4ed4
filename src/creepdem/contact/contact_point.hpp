#pragma once
// The motion and the loads at a contact point, written once for the pair loop's lanes and the
// walls: the second body's velocity relative to the first there, its tangential part, the
// force on the second body and the moment arm term n x Fs. Always inlined (vector clones).
#include "creepdem/geometry/vec3.hpp"

namespace creepdem {

// (v2 - v1) - (l1 w1 + l2 w2) x n: the second body's contact point relative to the first's.
[[gnu::always_inline]] inline Vec3 relative_contact_velocity(const Vec3& v_first, const Vec3& w_first,
                                                              double lever_first, const Vec3& v_second,
                                                              const Vec3& w_second, double lever_second,
                                                              const Vec3& unit_normal) {
  return v_second - v_first - cross(w_first * lever_first + w_second * lever_second, unit_normal);
}

// The part of a vector in the tangent plane: a - (a . n) n.
[[gnu::always_inline]] inline Vec3 tangential_part(const Vec3& a, const Vec3& unit_normal) {
  return a - unit_normal * dot(a, unit_normal);
}

// Fn n + Fs: the contact's force on the second body (the first feels the opposite).
[[gnu::always_inline]] inline Vec3 contact_force(const Vec3& unit_normal, double normal_force, const Vec3& shear) {
  return unit_normal * normal_force + shear;
}

}  // namespace creepdem
