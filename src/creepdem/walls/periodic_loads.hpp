#pragma once
// The periodic cell as a boundary the wall controls can drive: its Love-Weber stress and its
// affine stiffness, from the contacts' sums, written as the loads of six virtual walls, so that
// every wall control (stress servo, ratio, mean stress, constant volume, strain rate) and every
// measurement of the walls' stress works on the cell unchanged.
#include "creepdem/geometry/vec3.hpp"
#include "creepdem/walls/walls.hpp"

namespace creepdem {

// Sums over contacts of f_a l_a (N m, per axis: the diagonal of f (x) l) and of k_n (n_a l_a)^2
// (N m), l the branch between the centres, f the force on its far end; and for the tilt, of
// (f_x l_z + f_z l_x) / 2 and k_n (n_x l_z)^2 (the affine d(f_x l_z) / d gamma). The servos read
// these; the measurements sum the whole tensor themselves.
struct CellContactSums {
  Vec3 force_moment;
  Vec3 stiffness_moment;
  double shear_force_moment = 0.0;
  double shear_stiffness_moment = 0.0;

  CellContactSums& operator+=(const CellContactSums& o) {
    force_moment += o.force_moment;
    stiffness_moment += o.stiffness_moment;
    shear_force_moment += o.shear_force_moment;
    shear_stiffness_moment += o.shear_stiffness_moment;
    return *this;
  }
};

inline constexpr int cell_sum_count = 8;  // the numbers a contact adds to them (the pair loop's lanes)

// One contact's share: force on the far sphere `force`, branch `branch`, unit normal `normal`,
// normal stiffness `normal_stiffness` (N/m).
[[gnu::always_inline]] inline CellContactSums contact_share(const Vec3& force, const Vec3& branch, const Vec3& normal,
                                                            double normal_stiffness) {
  const Vec3 projected{normal.x * branch.x, normal.y * branch.y, normal.z * branch.z};
  const double sheared = normal.x * branch.z;
  return {{force.x * branch.x, force.y * branch.y, force.z * branch.z},
          {normal_stiffness * projected.x * projected.x, normal_stiffness * projected.y * projected.y,
           normal_stiffness * projected.z * projected.z},
          0.5 * (force.x * branch.z + force.z * branch.x),
          normal_stiffness * sheared * sheared};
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
    const double stress = sums.force_moment[a] / volume;
    const double stiffness = 2.0 * (sums.stiffness_moment[a] / volume) * area / walls.box.length(a);
    for (int side = 0; side < 2; ++side) {
      walls.loads.normal_force[wall_index(a, side)] = stress * area;
      walls.loads.stiffness[wall_index(a, side)] = stiffness;
    }
  }
}

}  // namespace creepdem
