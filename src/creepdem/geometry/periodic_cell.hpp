#pragma once
// A triply periodic box that deforms homogeneously: its lengths and its tilt (simple shear), the
// nearest image of a branch between two centres, and the affine velocity field of its
// deformation. A box that is not periodic has zero period, tilt and rates, for which every
// function here returns its input unchanged, bit for bit, so that the walled engine calls the
// same code.
#include <cmath>
#include <initializer_list>

#include "creepdem/geometry/box.hpp"
#include "creepdem/geometry/vec3.hpp"

namespace creepdem {

// x rounded to the nearest integer (ties to even), as arithmetic that vectorises: adding and
// taking away 1.5 * 2^52 drops the fraction. Exact for |x| < 2^51; 0 stays +0 or -0.
[[gnu::always_inline]] inline double round_to_integer(double x) {
  constexpr double shifter = 6755399441055744.0;  // 1.5 * 2^52
  return (x + shifter) - shifter;
}

// The branch component to the nearest image: d - L round(d / L) (as d - L round(d (1/L))), in
// [-L/2, L/2]. With L = 0 and 1/L = 0 (no periodicity), d itself.
[[gnu::always_inline]] inline double nearest_image(double d, double period, double inverse_period) {
  return d - period * round_to_integer(d * inverse_period);
}

// The cell's edges are (Lx, 0, 0), (0, Ly, 0) and (tilt, 0, Lz): a tilt shears it in x along z
// (simple shear, LAMMPS' xz). The lattice of images is the same for tilt and tilt - Lx, so the
// cell holds the tilt reduced to [-Lx/2, Lx/2], which keeps its faces at least
// Lx / sqrt(1 + (Lx / 2 Lz)^2) apart (LAMMPS flips the box for the same reason).
struct PeriodicCell {
  Vec3 origin;          // m, the cell's lower corner
  Vec3 period;          // m, its lengths; 0 for a box that is not periodic
  Vec3 inverse_period;  // 1/m, 1/period; 0 likewise
  double tilt = 0.0;    // m, the x offset of the image across the z faces, reduced
  // The homogeneous deformation: the velocity of the point x is origin_velocity + G (x - origin),
  // G diagonal (rate) but for G_xz = shear_rate.
  Vec3 origin_velocity;     // m/s
  Vec3 rate;                // 1/s, dL/dt / L per axis
  double shear_rate = 0.0;  // 1/s, G_xz = (d tilt/dt - rate_x tilt) / Lz

  // The cell of `box`, its faces moving at `lower_velocity` and `upper_velocity` (m/s), tilted
  // by `tilt` (m) changing at `tilt_velocity` (m/s).
  static PeriodicCell of(const Box& box, const Vec3& lower_velocity, const Vec3& upper_velocity, double tilt = 0.0,
                         double tilt_velocity = 0.0) {
    PeriodicCell cell{box.lower, {}, {}, 0.0, lower_velocity, {}, 0.0};
    for (int a = 0; a < 3; ++a) {
      cell.period[a] = box.length(a);
      cell.inverse_period[a] = 1.0 / box.length(a);
      cell.rate[a] = (upper_velocity[a] - lower_velocity[a]) / box.length(a);
    }
    if (tilt != 0.0 || tilt_velocity != 0.0) {
      cell.tilt = nearest_image(tilt, cell.period.x, cell.inverse_period.x);
      cell.shear_rate = (tilt_velocity - cell.rate.x * cell.tilt) * cell.inverse_period.z;
    }
    return cell;
  }

  bool periodic() const { return period.x > 0.0 || period.y > 0.0 || period.z > 0.0; }
  bool deforming() const { return rate.x != 0.0 || rate.y != 0.0 || rate.z != 0.0 || shear_rate != 0.0; }

  // The shortest of the branches from one centre to the images of another, exact for any branch
  // shorter than half the cell along each axis: the z turns first, which carry the tilt.
  [[gnu::always_inline]] Vec3 nearest(const Vec3& branch) const {
    const double turns_z = round_to_integer(branch.z * inverse_period.z);
    const double x = branch.x - tilt * turns_z;
    return {nearest_image(x, period.x, inverse_period.x), nearest_image(branch.y, period.y, inverse_period.y),
            branch.z - period.z * turns_z};
  }

  // The distance between the cell's opposite faces along each axis (m): its lengths, but along x
  // Lx Lz / sqrt(Lz^2 + tilt^2) once tilted.
  Vec3 widths() const {
    Vec3 w = period;
    if (tilt != 0.0) w.x = period.x * period.z / std::hypot(period.z, tilt);
    return w;
  }

  // How much faster the far end of `branch` moves than its near end, in the affine field.
  [[gnu::always_inline]] Vec3 affine_velocity_across(const Vec3& branch) const {
    return {rate.x * branch.x + shear_rate * branch.z, rate.y * branch.y, rate.z * branch.z};
  }

  // The affine field's velocity at x (m/s).
  [[gnu::always_inline]] Vec3 affine_velocity_at(const Vec3& x) const {
    return origin_velocity + affine_velocity_across(x - origin);
  }

  // x moved into the cell by whole edges: z into [origin, origin + Lz), then, along its sheared
  // row, x into [origin + tilt (z - origin) / Lz, + Lx), y into [origin, origin + Ly).
  Vec3 wrapped(const Vec3& x) const {
    Vec3 w = x;
    for (int a : {2, 1, 0})
      if (period[a] > 0.0) {
        const double row_start = a == 0 ? tilt * (w.z - origin.z) * inverse_period.z : 0.0;
        const double turns = std::floor((w[a] - origin[a] - row_start) * inverse_period[a]);
        w[a] -= period[a] * turns;
        if (a == 2) w.x -= tilt * turns;
        if (w[a] >= origin[a] + row_start + period[a]) {  // round-off at the upper face
          w[a] -= period[a];
          if (a == 2) w.x -= tilt;
        }
      }
    return w;
  }

  // The position in the cell's own frame (x along its sheared rows; y, z as they are), where
  // the cell is the box [origin, origin + period): for binning.
  Vec3 unsheared(const Vec3& x) const {
    return {x.x - tilt * (x.z - origin.z) * inverse_period.z, x.y, x.z};
  }
};

}  // namespace creepdem
