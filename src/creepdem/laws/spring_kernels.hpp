#pragma once
// The tangential spring's kernels every tangential law shares: the stored shear force turned
// into the new tangent plane, loaded by this step's tangential displacement at the contact's
// stiffness, and its elastic energy.
#include <cmath>

#include "creepdem/geometry/vec3.hpp"

namespace creepdem::laws {

// The stored shear force turned into the current tangent plane, keeping its magnitude, so that
// a rigid rotation of the pair neither creates nor destroys shear force. Branch-free (selects
// of unchanged values), so the lanes vectorise it: a zero force stays zero, one along the
// normal loses it.
[[gnu::always_inline]] inline Vec3 rotated_into_tangent_plane(const Vec3& shear_force, const Vec3& unit_normal) {
  const double before = norm_squared(shear_force);
  const Vec3 turned = shear_force - unit_normal * dot(shear_force, unit_normal);
  const double after = norm_squared(turned);
  const double rescale = after > 0.0 ? std::sqrt(before / after) : 1.0;
  return before == 0.0 ? shear_force : turned * rescale;
}

// Elastic trial: Fs - ks du_s, du_s = v_t dt the tangential displacement of the second body
// relative to the first over the step, ks the contact's tangential stiffness (N/m).
[[gnu::always_inline]] inline Vec3 elastic_trial_force(const Vec3& shear_force, const Vec3& tangential_velocity,
                                                        double time_step, double tangential_stiffness) {
  return shear_force - (tangential_velocity * time_step) * tangential_stiffness;
}

// Elastic energy stored in the tangential spring (J); none in a spring without stiffness.
inline double tangential_energy(const Vec3& shear_force, double tangential_stiffness) {
  return tangential_stiffness > 0.0 ? 0.5 * norm_squared(shear_force) / tangential_stiffness : 0.0;
}

}  // namespace creepdem::laws
