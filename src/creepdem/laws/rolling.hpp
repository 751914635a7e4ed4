#pragma once
// Rolling resistance: a moment that resists the relative rotation of two bodies about an axis
// in their tangent plane, the usual stand-in for grain shape (round grains roll too easily).
// The elastic-plastic spring of Iwashita & Oda (1998) as Ai et al. (2011) recommend it (their
// model C, without its dashpot: the spheres' local damping and the plastic limit dissipate):
//   Mr += -kr (w_first - w_second)_t dt,  |Mr| <= mu_r R* Fn,  kr = 2.25 (mu_r R*)^2 kn,
// with (.)_t the part in the tangent plane (the twist about the normal is left free, but for
// elastic_plastic_twisting's spring about the normal, below), kn the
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
  bool resists() const { return coefficient > 0.0; }  // a moment to compute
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

// Rolling resistance as elastic_plastic, and a twisting moment about the normal (Marshall
// 2009, LAMMPS' `twisting marshall`): Mt += -kt (w_first - w_second).n dt, kt = 0.5 ks a^2,
// |Mt| <= (2/3) mu_t a Fn, a = sqrt(R* delta) the contact radius, ks the tangential spring's.
struct ElasticPlasticTwisting {
  ElasticPlasticRolling rolling;
  double twisting_coefficient;  // mu_t

  static constexpr std::string_view name = "elastic_plastic_twisting";
  static constexpr std::string_view summary =
      "elastic_plastic rolling, and twisting Mt += -kt w_n dt, |Mt| <= (2/3) mu_t a Fn, kt = 0.5 ks a^2 (Marshall 2009)";
  static constexpr std::array keys{
      ElasticPlasticRolling::keys[0], ElasticPlasticRolling::keys[1], ElasticPlasticRolling::keys[2],
      LawKey{"contact.twisting_friction_coefficient", "-", 0.5, 0.0, 10.0, false,
             "mu_t of sphere-sphere contacts: the twisting moment is at most (2/3) mu_t a Fn, a = sqrt(R* delta)"},
      LawKey{"contact.wall_twisting_friction_coefficient", "-", 0.0, 0.0, 10.0, false,
             "mu_t of sphere-wall contacts (0: spheres twist freely on the walls)"}};
  static constexpr bool active = true;

  static ElasticPlasticTwisting from(const LawValues& values) {
    return {ElasticPlasticRolling::from(values), values.real("contact.twisting_friction_coefficient")};
  }
  static ElasticPlasticTwisting for_walls(const ElasticPlasticTwisting& law, const LawValues& values) {
    return {ElasticPlasticRolling::for_walls(law.rolling, values), values.real("contact.wall_twisting_friction_coefficient")};
  }
  bool resists() const { return rolling.resists() || twisting_coefficient > 0.0; }
  // The twisting spring adds nothing: on a sphere of its own its sqrt(I/kt) is that of a
  // translational 0.5 ks (R* delta) / (0.4 r^2) < ks, already within k_max.
  double largest_stiffness(double largest_normal_stiffness) const {
    return rolling.largest_stiffness(largest_normal_stiffness);
  }
  static std::string log_line(const LawValues& values) {
    return ElasticPlasticRolling::log_line(values) +
           fmt::format("twisting resistance: mu_t = {} (walls {}), kt = 0.5 ks a^2, a = sqrt(R* delta)\n",
                       values.real("contact.twisting_friction_coefficient"),
                       values.real("contact.wall_twisting_friction_coefficient"));
  }
};

// What a rolling law reads of its contact this step.
struct RollingInput {
  double normal_force;          // N
  double normal_stiffness;      // N/m, dFn/d(overlap)
  double tangential_stiffness;  // N/m, the tangential spring's
  double overlap;               // m
  double reduced_radius;        // m, R*
  double time_step;             // s
};

// kr of a contact, N m/rad.
[[gnu::always_inline]] inline double rolling_stiffness(const ElasticPlasticRolling& law, double normal_stiffness,
                                                        double reduced_radius) {
  const double lever = law.coefficient * reduced_radius;
  return law.stiffness_factor * lever * lever * normal_stiffness;
}

// A moment capped at `limit` in magnitude, by a select (the lanes vectorise it).
[[gnu::always_inline]] inline Vec3 capped(const Vec3& trial, double limit) {
  const double size = norm(trial);
  const double cap = size > limit ? limit / size : 1.0;
  return trial * cap;
}

// The rolling part of a moment: `history` (already in the tangent plane of `unit_normal`)
// loaded by the relative rotation (w_first - w_second)_t dt at kr, capped at mu_r R* Fn.
[[gnu::always_inline]] inline Vec3 rolling_part(const ElasticPlasticRolling& law, const Vec3& history,
                                                 const Vec3& unit_normal, const Vec3& relative_spin,
                                                 const RollingInput& in) {
  const Vec3 rolling = relative_spin - unit_normal * dot(relative_spin, unit_normal);
  const double stiffness = rolling_stiffness(law, in.normal_stiffness, in.reduced_radius);
  const Vec3 trial = history - rolling * (in.time_step * stiffness);
  return capped(trial, law.coefficient * in.reduced_radius * in.normal_force);
}

// The rolling moment on the first body after a step (N m): the history turned into the tangent
// plane, loaded by the relative rotation, capped. Branch-free (selects), so the lanes vectorise it.
[[gnu::always_inline]] inline Vec3 rolling_moment(const ElasticPlasticRolling& law, const Vec3& moment,
                                                   const Vec3& unit_normal, const Vec3& relative_spin,
                                                   const RollingInput& in) {
  return rolling_part(law, rotated_into_tangent_plane(moment, unit_normal), unit_normal, relative_spin, in);
}

// Elastic energy stored in the rolling spring (J).
inline double rolling_energy(const ElasticPlasticRolling& law, const Vec3& moment, const Vec3& /*unit_normal*/,
                             const RollingInput& in) {
  const double stiffness = rolling_stiffness(law, in.normal_stiffness, in.reduced_radius);
  return stiffness > 0.0 ? 0.5 * norm_squared(moment) / stiffness : 0.0;
}

// The twisting spring and its limit at a contact of radius a = sqrt(R* delta) (Marshall 2009):
// kt = 0.5 ks a^2 (N m/rad), |Mt| <= (2/3) mu_t a Fn.
[[gnu::always_inline]] inline double twisting_stiffness(const RollingInput& in) {
  return 0.5 * in.tangential_stiffness * in.reduced_radius * in.overlap;
}
[[gnu::always_inline]] inline double twisting_limit(double coefficient, const RollingInput& in) {
  return (2.0 / 3.0) * coefficient * std::sqrt(in.reduced_radius * in.overlap) * in.normal_force;
}

// Rolling and twisting: the history's part along the new normal is the twisting moment, the
// rest the rolling one (their squares sum to the history's: turned with the contact, its
// magnitude kept); each loaded by its part of the relative spin and capped by its own limit.
[[gnu::always_inline]] inline Vec3 rolling_moment(const ElasticPlasticTwisting& law, const Vec3& moment,
                                                   const Vec3& unit_normal, const Vec3& relative_spin,
                                                   const RollingInput& in) {
  const double twist = dot(moment, unit_normal);
  const Vec3 rolling = rolling_part(law.rolling, moment - unit_normal * twist, unit_normal, relative_spin, in);
  const double trial = twist - twisting_stiffness(in) * dot(relative_spin, unit_normal) * in.time_step;
  const double limit = twisting_limit(law.twisting_coefficient, in);
  const double twisted = trial > limit ? limit : (trial < -limit ? -limit : trial);
  return rolling + unit_normal * twisted;
}

inline double rolling_energy(const ElasticPlasticTwisting& law, const Vec3& moment, const Vec3& unit_normal,
                             const RollingInput& in) {
  const double twist = dot(moment, unit_normal);
  const double stiffness = twisting_stiffness(in);
  return rolling_energy(law.rolling, moment - unit_normal * twist, unit_normal, in) +
         (stiffness > 0.0 ? 0.5 * twist * twist / stiffness : 0.0);
}

}  // namespace creepdem::laws
