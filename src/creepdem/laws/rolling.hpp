#pragma once
// Rolling resistance: a moment that resists the relative rotation of two bodies about an axis
// in their tangent plane, the usual stand-in for grain shape (round grains roll too easily).
// The elastic-plastic spring of Iwashita & Oda (1998) as Ai et al. (2011) recommend it (their
// model C, without its dashpot: the spheres' local damping and the plastic limit dissipate):
//   Mr += -kr (w_first - w_second)_t dt,  |Mr| <= mu_r R* Fn,  kr = 2.25 (mu_r R*)^2 kn,
// with (.)_t the part in the tangent plane (the twist about the normal is left free), kn the
// contact's normal stiffness dFn/d(overlap) and R* its reduced radius (R* = r at a wall). The
// history Mr, the moment on the first body, turns with the tangent plane as the shear force
// does. Rate-independent under every friction law: docs/physics.md says why.
#include <array>
#include <cmath>
#include <string>
#include <string_view>

#include <fmt/format.h>

#include "creepdem/geometry/vec3.hpp"
#include "creepdem/laws/law_keys.hpp"
#include "creepdem/laws/spring_kernels.hpp"

namespace creepdem::laws {

struct NoRolling {
  static constexpr std::string_view name = "none";
  static constexpr std::string_view summary = "spheres roll freely (Table 1)";
  static constexpr std::array<LawKey, 0> keys{};
  static constexpr bool active = false;  // nothing to compute, no history kept
  static NoRolling from(const LawValues&) { return {}; }
  static NoRolling for_walls(const NoRolling&, const LawValues&) { return {}; }
  double largest_stiffness(double /*largest_normal_stiffness*/) const { return 0.0; }
  static std::string log_line(const LawValues&) { return {}; }
};

struct ElasticPlasticRolling {
  double coefficient;       // mu_r: the limit moment is mu_r R* Fn
  double stiffness_factor;  // kr = factor (mu_r R*)^2 kn

  static constexpr std::string_view name = "elastic_plastic";
  static constexpr std::string_view summary =
      "Mr += -kr w_r dt, |Mr| <= mu_r R* Fn, kr = 2.25 (mu_r R*)^2 kn (Iwashita & Oda 1998; Ai et al. 2011)";
  static constexpr std::array keys{
      LawKey{"contact.rolling_friction_coefficient", "-", 0.1, 0.0, 1.0, false,
             "mu_r of sphere-sphere contacts: the rolling moment is at most mu_r R* Fn"},
      LawKey{"contact.wall_rolling_friction_coefficient", "-", 0.0, 0.0, 1.0, false,
             "mu_r of sphere-wall contacts (0: spheres roll freely on the walls)"},
      LawKey{"contact.rolling_stiffness_factor", "-", 2.25, 0.0, 100.0, true,
             "kr = factor (mu_r R*)^2 kn (2.25: Iwashita & Oda 1998, Ai et al. 2011)"}};
  static constexpr bool active = true;
  static ElasticPlasticRolling from(const LawValues& values) {
    return {values.real("contact.rolling_friction_coefficient"), values.real("contact.rolling_stiffness_factor")};
  }
  static ElasticPlasticRolling for_walls(const ElasticPlasticRolling& law, const LawValues& values) {
    return {values.real("contact.wall_rolling_friction_coefficient"), law.stiffness_factor};
  }
  // The translational stiffness whose sqrt(m/k) is the rolling spring's sqrt(I/kr) on a sphere
  // of its own (I = 0.4 m r^2, R* <= r), for the time step.
  double largest_stiffness(double largest_normal_stiffness) const {
    return stiffness_factor * coefficient * coefficient * largest_normal_stiffness / 0.4;
  }
  static std::string log_line(const LawValues& values) {
    return fmt::format("rolling resistance elastic_plastic: mu_r = {} (walls {}), kr = {} (mu_r R*)^2 kn\n",
                       values.real("contact.rolling_friction_coefficient"),
                       values.real("contact.wall_rolling_friction_coefficient"),
                       values.real("contact.rolling_stiffness_factor"));
  }
};

// kr of a contact, N m/rad.
[[gnu::always_inline]] inline double rolling_stiffness(const ElasticPlasticRolling& law, double normal_stiffness,
                                                        double reduced_radius) {
  const double lever = law.coefficient * reduced_radius;
  return law.stiffness_factor * lever * lever * normal_stiffness;
}

// The rolling moment on the first body after a step (N m): the history turned into the tangent
// plane, loaded by the relative rotation (w_first - w_second)_t dt at kr, capped at mu_r R* Fn.
// Branch-free (selects), so the lanes vectorise it.
[[gnu::always_inline]] inline Vec3 rolling_moment(const ElasticPlasticRolling& law, const Vec3& moment,
                                                   const Vec3& unit_normal, const Vec3& relative_spin,
                                                   double normal_force, double normal_stiffness,
                                                   double reduced_radius, double time_step) {
  const Vec3 rolling = relative_spin - unit_normal * dot(relative_spin, unit_normal);
  const double stiffness = rolling_stiffness(law, normal_stiffness, reduced_radius);
  const Vec3 trial = rotated_into_tangent_plane(moment, unit_normal) - rolling * (time_step * stiffness);
  const double limit = law.coefficient * reduced_radius * normal_force;
  const double size = norm(trial);
  const double cap = size > limit ? limit / size : 1.0;
  return trial * cap;
}

// Elastic energy stored in the rolling spring (J).
inline double rolling_energy(const ElasticPlasticRolling& law, const Vec3& moment, double normal_stiffness,
                             double reduced_radius) {
  const double stiffness = rolling_stiffness(law, normal_stiffness, reduced_radius);
  return stiffness > 0.0 ? 0.5 * norm_squared(moment) / stiffness : 0.0;
}

}  // namespace creepdem::laws
