#pragma once
// Spheres carried by a periodic cell's deformation alone: each contact's tangential
// displacement over a step must be the change of its branch that the affine drift made.
#include <gtest/gtest.h>

#include <vector>

#include "creepdem/simulation/system.hpp"

namespace creepdem::testing {

// Every sphere held by infinite mass, at rest, on contacts that cannot slip and carry no shear
// force yet.
inline void hold_still(System& s) {
  s.model.friction_values.set("contact.friction_coefficient", 1e9);
  for (std::size_t i = 0; i < s.particles.size(); ++i) {
    s.particles.velocity[i] = s.particles.angular_velocity[i] = Vec3{};
    s.particles.inverse_mass[i] = s.particles.inverse_inertia[i] = 0.0;
  }
  for (ContactState& state : s.neighbours.state()) state.shear_force = Vec3{};
}

// After one step from positions `before` in `old_cell`: each touching contact's slip, -Fs/ks,
// is the tangential part of its branch's change to `tolerance` of that change. Returns the
// contacts checked.
inline long expect_slip_is_the_branch_change(const System& s, const std::vector<Vec3>& before,
                                             const PeriodicCell& old_cell, double tolerance) {
  const double ks = s.model.spring_values.real("contact.tangential_stiffness");
  const PeriodicCell cell = s.cell();
  long contacts = 0;
  for (std::size_t k = 0; k < s.neighbours.pair_count(); ++k) {
    const std::uint32_t i = s.neighbours.first()[k], j = s.neighbours.partner()[k];
    const Vec3 branch = cell.nearest(s.particles.position[j] - s.particles.position[i]);
    if (norm(branch) >= s.particles.radius[i] + s.particles.radius[j]) continue;
    const Vec3 old_branch = old_cell.nearest(before[j] - before[i]);
    const Vec3 n = branch * (1.0 / norm(branch));
    const Vec3 change = branch - old_branch;
    const Vec3 sheared = change - n * dot(change, n);  // the branch's tangential change
    const Vec3 slip = s.neighbours.state()[k].shear_force * (-1.0 / ks);
    EXPECT_GT(norm(sheared), 0.0) << k;
    EXPECT_LT(norm(slip - sheared), tolerance * norm(change)) << k;
    ++contacts;
  }
  return contacts;
}

}  // namespace creepdem::testing
