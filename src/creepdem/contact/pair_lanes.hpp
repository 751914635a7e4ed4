#pragma once
// Sphere pairs in contact, side by side: one array per quantity, so that the kinematics and
// the elastic trial of many contacts are one loop the compiler vectorises, as the friction
// laws' lanes are. The pair loop notes each contact's pair and spheres in a lane, runs
// `contact_kinematics`, a friction law and `contact_loads` over the lanes, then scatters.
//
// Each lane calls the one-contact kernels, whose branches are selects that pick an unchanged
// value, so the lanes give the same bits as the walls and outputs that call them one by one.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>

#include "creepdem/contact/contact_point.hpp"
#include "creepdem/contact/lane_copy.hpp"
#include "creepdem/geometry/periodic_cell.hpp"
#include "creepdem/geometry/sphere_pair.hpp"
#include "creepdem/geometry/vec3.hpp"
#include "creepdem/laws/friction_lanes.hpp"
#include "creepdem/laws/registry.hpp"
#include "creepdem/walls/periodic_loads.hpp"

namespace creepdem {

struct PairLanes {
  static constexpr int size = laws::contact_lanes;
  // The contact test notes pairs eight at a time: up to 7 past a full set of lanes, carried
  // over to the next set.
  static constexpr int overflow = 7;
  // Out of the contact test: which pair (its slot in the neighbour list, its first (lower) and
  // second sphere), the branch from the first sphere's centre to the second's (m) and both radii (m).
  std::uint32_t pair[size + overflow], first[size + overflow], second[size + overflow];
  double branch_x[size + overflow], branch_y[size + overflow], branch_z[size + overflow];
  double radius_first[size + overflow], radius_second[size + overflow];
  // Into the kinematics: both spheres' velocities and spins (copy_into_lanes).
  Vec3Lanes<size> first_velocity, second_velocity, first_spin, second_spin;
  // Out of the kinematics: unit normal, first to second, both lever arms (m) and the overlap
  // (m, at least 0).
  double normal_x[size], normal_y[size], normal_z[size];
  double lever_first[size], lever_second[size];
  double overlap[size];
  // Out of the loads: force on the second sphere (N; the first feels the opposite) and n x Fs
  // (N; the moment on a sphere is -lever * this).
  double force_x[size], force_y[size], force_z[size];
  double moment_x[size], moment_y[size], moment_z[size];
  // In a periodic cell, each contact's share of the cell's stress sums (walls/periodic_loads.hpp):
  // f_a l_a, then k_n (n_a l_a)^2, per axis (N m).
  double cell_share[cell_sum_count][size];
  // Normal force, shear history and the friction law's results.
  laws::FrictionLanes friction;
  // The rolling law's moment on the first sphere (N m): in, the history (copy_rolling_into_lanes);
  // out, this step's. Untouched without a rolling law.
  Vec3Lanes<size> rolling;
};

// Lane c noted (by the contact test) from slot `from`: the pair and its test's results.
inline void move_noted(PairLanes& p, int from, int c) {
  p.pair[c] = p.pair[from];
  p.first[c] = p.first[from];
  p.second[c] = p.second[from];
  p.branch_x[c] = p.branch_x[from];
  p.branch_y[c] = p.branch_y[from];
  p.branch_z[c] = p.branch_z[from];
  p.radius_first[c] = p.radius_first[from];
  p.radius_second[c] = p.radius_second[from];
}

// The lanes past a full set, where the contact test's last eight may overflow, zeroed, so
// that carry_over reads values that have been written (once, when the lanes are made).
inline void clear_overflow(PairLanes& p) {
  for (int c = PairLanes::size; c < PairLanes::size + PairLanes::overflow; ++c) {
    p.pair[c] = p.first[c] = p.second[c] = 0;
    p.branch_x[c] = p.branch_y[c] = p.branch_z[c] = p.radius_first[c] = p.radius_second[c] = 0.0;
  }
}

// The contacts noted past a full set moved to its start, all `overflow` lanes whatever their
// count (which says how many hold contacts): a copy of fixed size stays inline, where the
// counted one was eight calls to memcpy per set (1% of a step).
inline void carry_over(PairLanes& p) {
  for (int c = 0; c < PairLanes::overflow; ++c) move_noted(p, PairLanes::size + c, c);
}

// Both spheres' velocities and spins, and the pairs' shear histories and slips, copied into
// the lanes.
inline void copy_into_lanes(PairLanes& p, const Vec3* first_velocity, const Vec3* first_spin, const Vec3* velocity,
                            const Vec3* spin, const ContactState* state) {
  const int count = p.friction.count;
  laws::FrictionLanes& f = p.friction;
  static_assert(sizeof(ContactState) == 6 * sizeof(double) &&
                offsetof(ContactState, accumulated_slip) == 3 * sizeof(double));
  double* const history[4] = {f.shear_x, f.shear_y, f.shear_z, f.accumulated_slip};
  copy_records_into_lanes(&state[0].shear_force.x, 6, p.pair, count, 4, history);
  copy_into_lanes(first_velocity, p.first, count, p.first_velocity);
  copy_into_lanes(velocity, p.second, count, p.second_velocity);
  copy_into_lanes(first_spin, p.first, count, p.first_spin);
  copy_into_lanes(spin, p.second, count, p.second_spin);
}

// The pairs' rolling moments copied into the lanes.
inline void copy_rolling_into_lanes(PairLanes& p, const Vec3* rolling_moment) {
  copy_into_lanes(rolling_moment, p.pair, p.friction.count, p.rolling);
}

// Contact geometry, relative velocity at the contact point, the shear history turned into the
// new tangent plane and loaded by this step's tangential displacement (the elastic trial), the
// normal force and the tangential stiffness, and (if `tangential_speed_needed`) the contact
// point's tangential speed, and the rolling law's moment (where there is one): the kernels of geometry/sphere_pair.hpp, contact/contact_point.hpp
// the spring laws (laws/spring_kernels.hpp, laws/linear_spring.hpp, laws/hertz_mindlin.hpp)
// and laws/rolling.hpp, lane by lane. The branch and radii come from the contact test, the spheres' velocities and
// spins and the shear histories from the lanes (copy_into_lanes); the contact point's last
// speed is read by index, which the vector clones do with a gather. In a deforming periodic
// cell the spheres' velocities are relative to its affine field, whose difference across the
// branch joins the relative velocity (`cell`; none for walls). Always inlined: out of
// line it is compiled for the baseline only.
template <typename Normal, typename Tangential, typename Rolling = laws::NoRolling>
[[gnu::always_inline]] inline void contact_kinematics(PairLanes& p, const ContactState* __restrict state,
                                                      const laws::SpringLaws<Normal, Tangential>& springs,
                                                      double time_step, bool tangential_speed_needed,
                                                      const Rolling& rolling = {},
                                                      const PeriodicCell& cell = {}) {
  laws::FrictionLanes& f = p.friction;
  // The history as doubles: pair k's at 6k.
  const double* __restrict h = &state[0].shear_force.x;
  static_assert(offsetof(ContactState, friction_memory) == 5 * sizeof(double));
  for (int c = 0; c < f.count; ++c) {
    const std::int64_t k = 6 * static_cast<std::int64_t>(p.pair[c]);
    const double radius_first = p.radius_first[c], radius_second = p.radius_second[c];
    const SpherePair pair = sphere_pair_of_branch({p.branch_x[c], p.branch_y[c], p.branch_z[c]}, radius_first,
                                                  radius_second);
    const Vec3& n = pair.unit_normal;
    const ContactLevers levers = contact_levers(radius_first, radius_second, pair.overlap);
    Vec3 relative = relative_contact_velocity(p.first_velocity.at(c), p.first_spin.at(c), levers.first,
                                              p.second_velocity.at(c), p.second_spin.at(c), levers.second, n);
    // Zero with walls: adding it leaves every velocity as it was (but a -0 that turns +0).
    relative += cell.affine_velocity_across(pair.branch);
    const Vec3 tangential = tangential_part(relative, n);
    f.friction_memory[c] = h[k + 5];
    // The contact test compares squares; the overlap from the root may round to 0 or below.
    const double overlap = std::max(pair.overlap, 0.0);
    const double reduced_radius = reduced_radius_of(radius_first, radius_second);
    const double stiffness = laws::tangential_stiffness(springs.tangential, overlap, reduced_radius);
    const Vec3 shear = laws::elastic_trial_force(
        laws::rotated_into_tangent_plane({f.shear_x[c], f.shear_y[c], f.shear_z[c]}, n), tangential, time_step,
        stiffness);
    f.shear_x[c] = shear.x;
    f.shear_y[c] = shear.y;
    f.shear_z[c] = shear.z;
    f.tangential_stiffness[c] = stiffness;
    f.normal_force[c] = laws::normal_force(springs.normal, overlap, reduced_radius);
    if constexpr (Rolling::active) {
      const Vec3 moment = laws::rolling_moment(
          rolling, p.rolling.at(c), n, p.first_spin.at(c) - p.second_spin.at(c),
          {f.normal_force[c], laws::normal_stiffness(springs.normal, overlap, reduced_radius), stiffness, overlap,
           reduced_radius, time_step});
      p.rolling.x[c] = moment.x;
      p.rolling.y[c] = moment.y;
      p.rolling.z[c] = moment.z;
    }
    f.current_tangential_speed[c] = tangential_speed_needed ? norm(tangential) : 0.0;
    p.normal_x[c] = n.x;
    p.normal_y[c] = n.y;
    p.normal_z[c] = n.z;
    p.lever_first[c] = levers.first;
    p.lever_second[c] = levers.second;
    p.overlap[c] = overlap;
  }
}

// What each contact gives its spheres, after the friction law: Fn n + Fs on the second, and
// n x Fs for the moments.
[[gnu::always_inline]] inline void contact_loads(PairLanes& p) {
  const laws::FrictionLanes& f = p.friction;
  for (int c = 0; c < f.count; ++c) {
    const Vec3 n{p.normal_x[c], p.normal_y[c], p.normal_z[c]};
    const Vec3 shear{f.shear_x[c], f.shear_y[c], f.shear_z[c]};
    const Vec3 force = contact_force(n, f.normal_force[c], shear);
    const Vec3 moment = cross(n, shear);
    p.force_x[c] = force.x;
    p.force_y[c] = force.y;
    p.force_z[c] = force.z;
    p.moment_x[c] = moment.x;
    p.moment_y[c] = moment.y;
    p.moment_z[c] = moment.z;
  }
}

// Each contact's share of the periodic cell's stress sums, after contact_loads: a loop of its
// own, run only in a periodic cell, so that the walls' lanes never pay for it.
template <typename Normal, typename Tangential>
[[gnu::always_inline]] inline void cell_shares(PairLanes& p, const laws::SpringLaws<Normal, Tangential>& springs) {
  for (int c = 0; c < p.friction.count; ++c) {
    const double radius_first = p.radius_first[c], radius_second = p.radius_second[c];
    const Vec3 branch{p.branch_x[c], p.branch_y[c], p.branch_z[c]};
    const double stiffness =
        laws::normal_stiffness(springs.normal, p.overlap[c], reduced_radius_of(radius_first, radius_second));
    const CellContactSums share = contact_share({p.force_x[c], p.force_y[c], p.force_z[c]}, branch,
                                                {p.normal_x[c], p.normal_y[c], p.normal_z[c]}, stiffness);
    for (int a = 0; a < 3; ++a) {
      p.cell_share[a][c] = share.force_moment[a];
      p.cell_share[3 + a][c] = share.stiffness_moment[a];
    }
    p.cell_share[6][c] = share.shear_force_moment;
    p.cell_share[7][c] = share.shear_stiffness_moment;
  }
}

}  // namespace creepdem
