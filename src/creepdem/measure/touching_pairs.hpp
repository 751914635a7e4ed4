#pragma once
// The listed pairs whose spheres overlap now, with their forces: the contacts that outputs
// report (not the hot loop, which tests the overlap in lanes).
#include <cstdint>

#include "creepdem/geometry/sphere_pair.hpp"
#include "creepdem/simulation/system.hpp"

namespace creepdem {

struct TouchingPair {
  std::size_t i;
  std::uint32_t j;
  double normal_force;     // N, the normal law's over the overlap
  double shear_force;      // N, magnitude
  double rolling_moment;   // N m, magnitude (0 without a rolling law)
  const ContactState& state;
};

// Calls visit(const TouchingPair&) for each touching pair, in list order (i < j's row).
template <typename Visit>
void for_each_touching_pair(const System& s, Visit&& visit) {
  const Particles& p = s.particles;
  const auto& row_start = s.neighbours.row_start();
  const std::vector<Vec3>& rolling = s.neighbours.rolling_moment();
  const PeriodicCell cell = s.cell();
  laws::with_springs(s.model, [&](const auto& springs) {
    for (std::size_t i = 0; i < p.size(); ++i)
      for (std::uint32_t k = row_start[i]; k < row_start[i + 1]; ++k) {
        const std::uint32_t j = s.neighbours.partner()[k];
        const double normal_overlap =
            sphere_pair_in(cell, p.position[i], p.radius[i], p.position[j], p.radius[j]).overlap;
        if (normal_overlap <= 0.0) continue;
        const ContactState& state = s.neighbours.state()[k];
        const double normal_force =
            laws::normal_force(springs.normal, normal_overlap, reduced_radius_of(p.radius[i], p.radius[j]));
        visit(TouchingPair{i, j, normal_force, norm(state.shear_force), k < rolling.size() ? norm(rolling[k]) : 0.0,
                           state});
      }
  });
}

}  // namespace creepdem
