#pragma once
// The periodic cell as a boundary the wall controls can drive: its Love-Weber stress and its
// affine stiffness, from the contacts' sums, written as the loads of six virtual walls, so that
// every wall control (stress servo, ratio, mean stress, constant volume, strain rate) and every
// measurement of the walls' stress works on the cell unchanged.
#include <array>

#include "creepdem/geometry/vec3.hpp"
#include "creepdem/walls/walls.hpp"

namespace creepdem {

// Sums over contacts of f (x) l (symmetric part, N m: xx, yy, zz, xy, yz, zx) and of
// k_n (n_a l_a)^2 (N m, per axis), l the branch between the centres, f the force on its far end.
struct CellContactSums {
  std::array<double, 6> force_moment{};
  Vec3 stiffness_moment;

  CellContactSums& operator+=(const CellContactSums& o) {
    for (int c = 0; c < 6; ++c) force_moment[c] += o.force_moment[c];
    stiffness_moment += o.stiffness_moment;
    return *this;
  }
};

// One contact's share: force on the far sphere `force`, branch `branch`, unit normal `normal`,
// normal stiffness `normal_stiffness` (N/m).
[[gnu::always_inline]] inline void add_contact_share(CellContactSums& sums, const Vec3& force, const Vec3& branch,
                                                     const Vec3& normal, double normal_stiffness) {
  sums.force_moment[0] += force.x * branch.x;
  sums.force_moment[1] += force.y * branch.y;
  sums.force_moment[2] += force.z * branch.z;
  sums.force_moment[3] += 0.5 * (force.x * branch.y + force.y * branch.x);
  sums.force_moment[4] += 0.5 * (force.y * branch.z + force.z * branch.y);
  sums.force_moment[5] += 0.5 * (force.z * branch.x + force.x * branch.z);
  const Vec3 projected{normal.x * branch.x, normal.y * branch.y, normal.z * branch.z};
  sums.stiffness_moment.x += normal_stiffness * projected.x * projected.x;
  sums.stiffness_moment.y += normal_stiffness * projected.y * projected.y;
  sums.stiffness_moment.z += normal_stiffness * projected.z * projected.z;
}

// The cell's loads as the walls' (compression positive): on each pair of faces normal to axis a,
// sigma_aa A_a, with sigma = (1/V) sum f (x) l; and the stiffness a wall pair would need for the
// servo (walls/servo.hpp) to remove its fraction of the stress error per step: the box then
// shrinks by the strain d(sigma_aa) / E_a, E_a = (1/V) sum k_n (n_a l_a)^2 the affine estimate of
// d sigma_aa / d e_aa, so the faces' stiffness is 2 E_a A_a / L_a.
inline void set_cell_loads(Walls& walls, const CellContactSums& sums) {
  walls.loads.clear();
  const double volume = walls.box.volume();
  for (int a = 0; a < 3; ++a) {
    const double area = walls.box.face_area(a);
    const double stress = sums.force_moment[static_cast<std::size_t>(a)] / volume;
    const double stiffness = 2.0 * (sums.stiffness_moment[a] / volume) * area / walls.box.length(a);
    for (int side = 0; side < 2; ++side) {
      walls.loads.normal_force[wall_index(a, side)] = stress * area;
      walls.loads.stiffness[wall_index(a, side)] = stiffness;
    }
  }
}

}  // namespace creepdem
