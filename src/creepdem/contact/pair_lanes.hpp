#pragma once
// Sphere pairs in contact, side by side: one array per quantity, so that the kinematics and
// the elastic trial of many contacts are one loop the compiler vectorises, as the friction
// laws' lanes are. The pair loop notes each contact's pair and spheres in a lane, runs
// `contact_kinematics`, a friction law and `contact_loads` over the lanes, then scatters.
//
// Each lane does exactly the IEEE operations, in the order, of the one-pair formulas (the
// Vec3 expressions in the comments), with branches as selects that pick an unchanged value,
// so the results are the same bits as the one-pair form's (and as before these lanes existed).
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>

#include "creepdem/contact/lane_copy.hpp"
#include "creepdem/geometry/vec3.hpp"
#include "creepdem/laws/friction_lanes.hpp"
#include "creepdem/laws/registry.hpp"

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
  // Out of the kinematics: unit normal, first to second, and both lever arms (m).
  double normal_x[size], normal_y[size], normal_z[size];
  double lever_first[size], lever_second[size];
  // Out of the loads: force on the second sphere (N; the first feels the opposite) and n x Fs
  // (N; the moment on a sphere is -lever * this).
  double force_x[size], force_y[size], force_z[size];
  double moment_x[size], moment_y[size], moment_z[size];
  // Normal force, shear history and the friction law's results.
  laws::FrictionLanes friction;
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
  copy_rows_into_lanes(&state[0].shear_force.x, 6, p.pair, count, 4, history);
  copy_into_lanes(first_velocity, p.first, count, p.first_velocity);
  copy_into_lanes(velocity, p.second, count, p.second_velocity);
  copy_into_lanes(first_spin, p.first, count, p.first_spin);
  copy_into_lanes(spin, p.second, count, p.second_spin);
}

// Contact geometry, relative velocity at the contact point, the shear history turned into the
// new tangent plane and loaded by this step's tangential displacement (the elastic trial), the
// normal force, and (if `tangential_speed_needed`) the contact point's tangential speed. The
// branch and radii come from the contact test, the spheres' velocities and spins and the shear
// histories from the lanes (copy_into_lanes); the contact point's last speed is read by index,
// which the vector clones do with a gather. Always inlined: out of line it is compiled for the
// baseline only.
[[gnu::always_inline]] inline void contact_kinematics(PairLanes& p, const ContactState* __restrict state,
                                                      const laws::ContactModel& model, double time_step,
                                                      bool tangential_speed_needed) {
  laws::FrictionLanes& f = p.friction;
  const double normal_stiffness = model.normal.stiffness, tangential_stiffness = model.tangential.stiffness;
  // The history as doubles: pair k's at 6k.
  const double* __restrict h = &state[0].shear_force.x;
  static_assert(offsetof(ContactState, tangential_speed) == 5 * sizeof(double));
  for (int c = 0; c < f.count; ++c) {
    const std::int64_t k = 6 * static_cast<std::int64_t>(p.pair[c]);
    const double radius_first = p.radius_first[c], radius_second = p.radius_second[c];
    const double bx = p.branch_x[c], by = p.branch_y[c], bz = p.branch_z[c];  // x_second - x_first
    // unit_normal = branch * (1 / |branch|); overlap = r1 + r2 - |branch|
    const double distance = std::sqrt(bx * bx + by * by + bz * bz);
    const double inverse_distance = 1.0 / distance;
    const double nx = bx * inverse_distance, ny = by * inverse_distance, nz = bz * inverse_distance;
    const double normal_overlap = (radius_first + radius_second) - distance;
    // Both lever arms end at the same contact point, mid-way through the overlap.
    const double lever_first = radius_first - 0.5 * normal_overlap;
    const double lever_second = radius_second - 0.5 * normal_overlap;
    // relative = (v2 - v1) - (l1 w1 + l2 w2) x n
    const double ax = p.first_spin.x[c] * lever_first + p.second_spin.x[c] * lever_second;
    const double ay = p.first_spin.y[c] * lever_first + p.second_spin.y[c] * lever_second;
    const double az = p.first_spin.z[c] * lever_first + p.second_spin.z[c] * lever_second;
    const double rx = (p.second_velocity.x[c] - p.first_velocity.x[c]) - (ay * nz - az * ny);
    const double ry = (p.second_velocity.y[c] - p.first_velocity.y[c]) - (az * nx - ax * nz);
    const double rz = (p.second_velocity.z[c] - p.first_velocity.z[c]) - (ax * ny - ay * nx);
    // tangential = relative - (relative . n) n
    const double along_normal = rx * nx + ry * ny + rz * nz;
    const double tx = rx - nx * along_normal, ty = ry - ny * along_normal, tz = rz - nz * along_normal;
    // laws::rotate_into_tangent_plane: Fs - (Fs . n) n, rescaled to |Fs| (unchanged if Fs = 0).
    const double sx = f.shear_x[c], sy = f.shear_y[c], sz = f.shear_z[c];
    f.tangential_speed[c] = h[k + 5];
    const double before = sx * sx + sy * sy + sz * sz;
    const double shear_along_normal = sx * nx + sy * ny + sz * nz;
    const double px = sx - nx * shear_along_normal, py = sy - ny * shear_along_normal,
                 pz = sz - nz * shear_along_normal;
    const double after = px * px + py * py + pz * pz;
    const double rescale = after > 0.0 ? std::sqrt(before / after) : 1.0;
    const bool unloaded = before == 0.0;
    // laws::add_elastic_increment: Fs -= ks (v_t dt)
    f.shear_x[c] = (unloaded ? sx : px * rescale) - (tx * time_step) * tangential_stiffness;
    f.shear_y[c] = (unloaded ? sy : py * rescale) - (ty * time_step) * tangential_stiffness;
    f.shear_z[c] = (unloaded ? sz : pz * rescale) - (tz * time_step) * tangential_stiffness;
    // The contact test compares squares; the overlap from the root may round to 0 or below.
    f.normal_force[c] = normal_stiffness * std::max(normal_overlap, 0.0);
    f.current_tangential_speed[c] = tangential_speed_needed ? std::sqrt(tx * tx + ty * ty + tz * tz) : 0.0;
    p.normal_x[c] = nx;
    p.normal_y[c] = ny;
    p.normal_z[c] = nz;
    p.lever_first[c] = lever_first;
    p.lever_second[c] = lever_second;
  }
}

// What each contact gives its spheres, after the friction law: Fn n + Fs on the second, and
// n x Fs for the moments.
[[gnu::always_inline]] inline void contact_loads(PairLanes& p) {
  const laws::FrictionLanes& f = p.friction;
  for (int c = 0; c < f.count; ++c) {
    const double nx = p.normal_x[c], ny = p.normal_y[c], nz = p.normal_z[c];
    const double sx = f.shear_x[c], sy = f.shear_y[c], sz = f.shear_z[c];
    const double fn = f.normal_force[c];
    p.force_x[c] = nx * fn + sx;
    p.force_y[c] = ny * fn + sy;
    p.force_z[c] = nz * fn + sz;
    p.moment_x[c] = ny * sz - nz * sy;
    p.moment_y[c] = nz * sx - nx * sz;
    p.moment_z[c] = nx * sy - ny * sx;
  }
}

}  // namespace creepdem
