#pragma once
// Hertz's normal contact of elastic spheres and Mindlin's no-slip tangential stiffness, from
// the grains' shear modulus G and Poisson ratio nu; a wall is a flat of the grains' material
// unless contact.wall_shear_modulus and wall_poisson_ratio give it its own. With the Hertz
// contact radius a = sqrt(R* overlap):
//   Fn = (4/3) E* a overlap,  dFn/d(overlap) = 2 E* a,  kt = 8 G* a,
//   1/E* = (1 - nu1^2)/E1 + (1 - nu2^2)/E2,  1/G* = (2 - nu1)/G1 + (2 - nu2)/G2  (E = 2 G (1 + nu)),
// for one material E* = G / (1 - nu), G* = G / (2 (2 - nu)).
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

// An elastic material: shear modulus (Pa) and Poisson ratio.
struct Elastic {
  double shear_modulus, poisson_ratio;
  double compliance() const { return (1.0 - poisson_ratio) / (2.0 * shear_modulus); }  // (1 - nu^2)/E, 1/Pa
  double shear_compliance() const { return (2.0 - poisson_ratio) / shear_modulus; }  // 1/Pa
};

inline Elastic grains_of(const LawValues& values) {
  return {values.real("contact.shear_modulus"), values.real("contact.poisson_ratio")};
}

inline Elastic walls_of(const LawValues& values, const WallMaterial& wall) {
  const Elastic grains = grains_of(values);
  return {wall.shear_modulus.value_or(grains.shear_modulus), wall.poisson_ratio.value_or(grains.poisson_ratio)};
}

// E* and G* of two bodies, Pa; of one material, by its closed forms (their rounding is the
// one the stored results were made with).
inline double hertz_modulus(const Elastic& a, const Elastic& b) {
  if (a.shear_modulus == b.shear_modulus && a.poisson_ratio == b.poisson_ratio)
    return a.shear_modulus / (1.0 - a.poisson_ratio);
  return 1.0 / (a.compliance() + b.compliance());
}
inline double mindlin_modulus(const Elastic& a, const Elastic& b) {
  if (a.shear_modulus == b.shear_modulus && a.poisson_ratio == b.poisson_ratio)
    return a.shear_modulus / (2.0 * (2.0 - a.poisson_ratio));
  return 1.0 / (a.shear_compliance() + b.shear_compliance());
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
    return {hertz_modulus(grains_of(values), grains_of(values)), values.real("contact.design_overlap_ratio")};
  }
  static HertzNormal for_walls(const HertzNormal& law, const LawValues& values, const WallMaterial& wall) {
    return {hertz_modulus(grains_of(values), walls_of(values, wall)), law.design_overlap_ratio};
  }
  static std::string log_line(const LawValues& values) {
    return fmt::format("hertz: G = {:.4g} Pa, nu = {} -> E* = {:.4g} Pa; time step for overlaps up to {} of R*\n",
                       values.real("contact.shear_modulus"), values.real("contact.poisson_ratio"),
                       from(values).modulus, values.real("contact.design_overlap_ratio"));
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
    return {mindlin_modulus(grains_of(values), grains_of(values)), values.real("contact.design_overlap_ratio")};
  }
  static MindlinTangential for_walls(const MindlinTangential& law, const LawValues& values, const WallMaterial& wall) {
    return {mindlin_modulus(grains_of(values), walls_of(values, wall)), law.design_overlap_ratio};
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
