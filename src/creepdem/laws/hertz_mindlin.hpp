#pragma once
// Hertz's normal contact of elastic spheres and Mindlin's no-slip tangential stiffness, from
// the grains' shear modulus G and Poisson ratio nu (one material; a wall is a flat of the same
// material). With the Hertz contact radius a = sqrt(R* overlap):
//   Fn = (4/3) E* a overlap,  dFn/d(overlap) = 2 E* a,  kt = 8 G* a,
//   E* = E / (2 (1 - nu^2)) = G / (1 - nu),  G* = G / (2 (2 - nu))   (E = 2 G (1 + nu)).
// The tangential force stays incremental (laws/spring_kernels.hpp) at the current kt, its
// history not rescaled as the overlap shrinks, as LIGGGHTS' `tangential history` does; the
// friction law bounds it (docs/physics.md says what that leaves out).
#include <array>
#include <cmath>
#include <string>
#include <string_view>

#include <fmt/format.h>

#include "creepdem/laws/law_keys.hpp"
#include "creepdem/laws/spring_kernels.hpp"

namespace creepdem::laws {

inline constexpr std::array hertz_mindlin_keys{
    LawKey{"contact.shear_modulus", "Pa", 29e9, 0.0, key_unbounded, true,
           "shear modulus G of the grains (29 GPa: quartz sand)"},
    LawKey{"contact.poisson_ratio", "-", 0.15, 0.0, 0.5, false, "Poisson ratio nu of the grains"},
    LawKey{"contact.design_overlap_ratio", "-", 0.03, 0.0, 1.0, true,
           "largest overlap expected, as a fraction of R*: the stiffness there sets the time step"}};

// E* of two spheres (or a sphere and a flat) of the one material, Pa.
inline double hertz_modulus(const LawValues& values) {
  return values.real("contact.shear_modulus") / (1.0 - values.real("contact.poisson_ratio"));
}

// The Hertz contact radius sqrt(R* overlap), m.
[[gnu::always_inline]] inline double contact_radius(double normal_overlap, double reduced_radius) {
  return std::sqrt(reduced_radius * normal_overlap);
}

struct HertzNormal {
  double modulus;               // E*, Pa
  double design_overlap_ratio;  // largest overlap / R* the time step is chosen for

  static constexpr std::string_view name = "hertz";
  static constexpr std::string_view summary = "Fn = (4/3) E* sqrt(R*) overlap^1.5, E* from G and nu";
  static constexpr std::array keys = hertz_mindlin_keys;
  static constexpr bool stiffens = true;  // as sqrt(overlap): the time step holds to the design overlap
  static HertzNormal from(const LawValues& values) {
    return {hertz_modulus(values), values.real("contact.design_overlap_ratio")};
  }
  static HertzNormal for_walls(const HertzNormal& law, double /*wall_stiffness*/) { return law; }
  static std::string log_line(const LawValues& values) {
    return fmt::format("hertz: G = {:.4g} Pa, nu = {} -> E* = {:.4g} Pa; time step for overlaps up to {} of R*\n",
                       values.real("contact.shear_modulus"), values.real("contact.poisson_ratio"),
                       hertz_modulus(values), values.real("contact.design_overlap_ratio"));
  }
  double largest_stiffness(double largest_reduced_radius) const {
    return 2.0 * modulus * largest_reduced_radius * std::sqrt(design_overlap_ratio);
  }
};

[[gnu::always_inline]] inline double normal_force(const HertzNormal& law, double normal_overlap,
                                                   double reduced_radius) {
  return (4.0 / 3.0) * law.modulus * contact_radius(normal_overlap, reduced_radius) * normal_overlap;
}

[[gnu::always_inline]] inline double normal_stiffness(const HertzNormal& law, double normal_overlap,
                                                       double reduced_radius) {
  return 2.0 * law.modulus * contact_radius(normal_overlap, reduced_radius);
}

// (8/15) E* sqrt(R*) overlap^2.5, J.
inline double normal_energy(const HertzNormal& law, double normal_overlap, double reduced_radius) {
  return (8.0 / 15.0) * law.modulus * contact_radius(normal_overlap, reduced_radius) * normal_overlap *
         normal_overlap;
}

struct MindlinTangential {
  double modulus;               // G*, Pa
  double design_overlap_ratio;  // as HertzNormal's

  static constexpr std::string_view name = "mindlin";
  static constexpr std::string_view summary = "Fs += -kt * du_s, kt = 8 G* sqrt(R* overlap) (no-slip Mindlin)";
  static constexpr std::array keys = hertz_mindlin_keys;
  static constexpr bool stiffens = true;
  static MindlinTangential from(const LawValues& values) {
    const double nu = values.real("contact.poisson_ratio");
    return {values.real("contact.shear_modulus") / (2.0 * (2.0 - nu)), values.real("contact.design_overlap_ratio")};
  }
  static std::string log_line(const LawValues& values) {
    return fmt::format("mindlin: G* = {:.4g} Pa\n", from(values).modulus);
  }
  double largest_stiffness(double largest_reduced_radius) const {
    return 8.0 * modulus * largest_reduced_radius * std::sqrt(design_overlap_ratio);
  }
};

[[gnu::always_inline]] inline double tangential_stiffness(const MindlinTangential& law, double normal_overlap,
                                                           double reduced_radius) {
  return 8.0 * law.modulus * contact_radius(normal_overlap, reduced_radius);
}

}  // namespace creepdem::laws
