#pragma once
// Linear normal and incremental linear tangential springs (Table 1 of the paper).
// Stateless kernels over a parameter struct and a per-contact state.
#include "creepdem/geometry/vec3.hpp"
#include "creepdem/laws/contact_state.hpp"

namespace creepdem::laws {

struct LinearNormal {
  double stiffness;  // kn, N/m
};

// Normal contact force magnitude (N); no tension, so callers pass overlap > 0.
inline double normal_force(const LinearNormal& law, double normal_overlap) { return law.stiffness * normal_overlap; }

// Elastic energy stored in the normal spring (J).
inline double normal_energy(const LinearNormal& law, double normal_overlap) {
  return 0.5 * law.stiffness * normal_overlap * normal_overlap;
}

struct LinearTangential {
  double stiffness;  // ks, N/m
};

// Turns the stored shear force into the current tangent plane, keeping its magnitude,
// so that a rigid rotation of the pair neither creates nor destroys shear force.
inline void rotate_into_tangent_plane(Vec3& shear_force, const Vec3& unit_normal) {
  const double before = norm_squared(shear_force);
  if (before == 0.0) return;
  shear_force -= dot(shear_force, unit_normal) * unit_normal;
  const double after = norm_squared(shear_force);
  if (after > 0.0) shear_force *= std::sqrt(before / after);
}

// Elastic trial: Fs += -ks * du_s, du_s the tangential displacement of the second body
// relative to the first over the step.
inline void add_elastic_increment(const LinearTangential& law, Vec3& shear_force, const Vec3& tangential_displacement) {
  shear_force -= law.stiffness * tangential_displacement;
}

// Elastic energy stored in the tangential spring (J).
inline double tangential_energy(const LinearTangential& law, const Vec3& shear_force) {
  return 0.5 * norm_squared(shear_force) / law.stiffness;
}

}  // namespace creepdem::laws
