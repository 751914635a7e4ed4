#pragma once
// Linear normal and incremental linear tangential springs (Table 1 of the paper).
// Stateless kernels over a parameter struct, written once for the pair loop's lanes, the walls
// and the outputs; always inlined, so that the lanes' vector clones compile them at their width.
//
// Every normal law has the kernels normal_force, normal_stiffness and normal_energy of
// (law, overlap, reduced radius R* = r1 r2 / (r1 + r2), R* = r at a wall), `largest_stiffness`
// (for the time step); every tangential law has tangential_stiffness of the same arguments;
// both have `for_walls`, their form at walls (of the grains' material unless contact.wall_*
// says otherwise). The tangential spring's increment, its rotation and its energy are shared
// (laws/spring_kernels.hpp).
#include <array>
#include <string>
#include <string_view>

#include "creepdem/laws/law_keys.hpp"
#include "creepdem/laws/spring_kernels.hpp"

namespace creepdem::laws {

struct LinearNormal {
  double stiffness;  // kn, N/m

  static constexpr std::string_view name = "linear";
  static constexpr std::string_view summary = "Fn = kn * overlap (Table 1)";
  static constexpr std::array keys{LawKey{"contact.normal_stiffness", "N/m", 1e6, 0.0, key_unbounded, true,
                                          "kn of sphere-sphere contacts"}};
  static constexpr bool stiffens = false;  // its stiffness does not grow with the overlap
  static LinearNormal from(const LawValues& values) { return {values.real("contact.normal_stiffness")}; }
  // Sphere-wall contacts have their own kn (contact.wall_normal_stiffness, kn unless set).
  static LinearNormal for_walls(const LinearNormal& law, const LawValues&, const WallMaterial& wall) {
    return {wall.normal_stiffness.value_or(law.stiffness)};
  }
  double largest_stiffness(double /*largest_reduced_radius*/) const { return stiffness; }
  static std::string log_line(const LawValues&) { return {}; }  // Table 1's, said by the scenario
};

// Normal contact force magnitude (N); no tension, so callers pass overlap >= 0.
[[gnu::always_inline]] inline double normal_force(const LinearNormal& law, double normal_overlap,
                                                   double /*reduced_radius*/) {
  return law.stiffness * normal_overlap;
}

// dFn/d(overlap), N/m: what the wall servo divides by.
[[gnu::always_inline]] inline double normal_stiffness(const LinearNormal& law, double /*normal_overlap*/,
                                                       double /*reduced_radius*/) {
  return law.stiffness;
}

// Elastic energy stored in the normal spring (J).
inline double normal_energy(const LinearNormal& law, double normal_overlap, double /*reduced_radius*/) {
  return 0.5 * law.stiffness * normal_overlap * normal_overlap;
}

struct LinearTangential {
  double stiffness;  // ks, N/m

  static constexpr std::string_view name = "linear_incremental";
  static constexpr std::string_view summary = "Fs += -ks * du_s, history rotated into the tangent plane";
  static constexpr std::array keys{LawKey{"contact.tangential_stiffness", "N/m", 1e6, 0.0, key_unbounded, true,
                                          "ks of sphere-sphere and sphere-wall contacts"}};
  static constexpr bool stiffens = false;
  static LinearTangential from(const LawValues& values) { return {values.real("contact.tangential_stiffness")}; }
  static LinearTangential for_walls(const LinearTangential& law, const LawValues&, const WallMaterial&) { return law; }
  double largest_stiffness(double /*largest_reduced_radius*/) const { return stiffness; }
  static std::string log_line(const LawValues&) { return {}; }
};

// ks of a contact, N/m.
[[gnu::always_inline]] inline double tangential_stiffness(const LinearTangential& law, double /*normal_overlap*/,
                                                           double /*reduced_radius*/) {
  return law.stiffness;
}

}  // namespace creepdem::laws
