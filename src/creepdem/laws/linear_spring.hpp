#pragma once
// Linear normal and incremental linear tangential springs (Table 1 of the paper).
// Stateless kernels over a parameter struct, written once for the pair loop's lanes, the walls
// and the outputs; always inlined, so that the lanes' vector clones compile them at their width.
#include <array>
#include <string_view>

#include "creepdem/geometry/vec3.hpp"
#include "creepdem/laws/contact_state.hpp"
#include "creepdem/laws/law_keys.hpp"

namespace creepdem::laws {

struct LinearNormal {
  double stiffness;  // kn, N/m

  static constexpr std::string_view name = "linear";
  static constexpr std::string_view summary = "Fn = kn * overlap (Table 1)";
  static constexpr std::array keys{LawKey{"contact.normal_stiffness", "N/m", 1e6, 0.0, key_unbounded, true,
                                          "kn of sphere-sphere contacts"}};
  static LinearNormal from(const LawValues& values) { return {values.real("contact.normal_stiffness")}; }
};

// Normal contact force magnitude (N); no tension, so callers pass overlap > 0.
[[gnu::always_inline]] inline double normal_force(const LinearNormal& law, double normal_overlap) {
  return law.stiffness * normal_overlap;
}

// Elastic energy stored in the normal spring (J).
inline double normal_energy(const LinearNormal& law, double normal_overlap) {
  return 0.5 * law.stiffness * normal_overlap * normal_overlap;
}

struct LinearTangential {
  double stiffness;  // ks, N/m

  static constexpr std::string_view name = "linear_incremental";
  static constexpr std::string_view summary = "Fs += -ks * du_s, history rotated into the tangent plane";
  static constexpr std::array keys{LawKey{"contact.tangential_stiffness", "N/m", 1e6, 0.0, key_unbounded, true,
                                          "ks of sphere-sphere and sphere-wall contacts"}};
  static LinearTangential from(const LawValues& values) { return {values.real("contact.tangential_stiffness")}; }
};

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
// relative to the first over the step.
[[gnu::always_inline]] inline Vec3 elastic_trial_force(const LinearTangential& law, const Vec3& shear_force,
                                                        const Vec3& tangential_velocity, double time_step) {
  return shear_force - (tangential_velocity * time_step) * law.stiffness;
}

// Elastic energy stored in the tangential spring (J).
inline double tangential_energy(const LinearTangential& law, const Vec3& shear_force) {
  return 0.5 * norm_squared(shear_force) / law.stiffness;
}

}  // namespace creepdem::laws
