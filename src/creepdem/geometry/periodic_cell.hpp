#pragma once
// A triply periodic box that deforms homogeneously: its lengths, the nearest image of a branch
// between two centres, and the affine velocity field of its deformation. A box that is not
// periodic has zero period and rate, for which every function here returns its input unchanged,
// bit for bit, so that the walled engine calls the same code.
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

struct PeriodicCell {
  Vec3 origin;          // m, the cell's lower corner
  Vec3 period;          // m, its lengths; 0 for a box that is not periodic
  Vec3 inverse_period;  // 1/m, 1/period; 0 likewise
  // The homogeneous deformation: the velocity of the point x is origin_velocity + rate (x) (x -
  // origin), component by component (an orthorhombic cell: no shear of its axes).
  Vec3 origin_velocity;  // m/s
  Vec3 rate;             // 1/s, dL/dt / L per axis

  // The cell of `box`, its faces moving at `lower_velocity` and `upper_velocity` (m/s).
  static PeriodicCell of(const Box& box, const Vec3& lower_velocity, const Vec3& upper_velocity) {
    PeriodicCell cell{box.lower, {}, {}, lower_velocity, {}};
    for (int a = 0; a < 3; ++a) {
      cell.period[a] = box.length(a);
      cell.inverse_period[a] = 1.0 / box.length(a);
      cell.rate[a] = (upper_velocity[a] - lower_velocity[a]) / box.length(a);
    }
    return cell;
  }

  bool periodic() const { return period.x > 0.0 || period.y > 0.0 || period.z > 0.0; }
  bool deforming() const { return rate.x != 0.0 || rate.y != 0.0 || rate.z != 0.0; }

  // The shortest of the branches from one centre to the images of another.
  [[gnu::always_inline]] Vec3 nearest(const Vec3& branch) const {
    return {nearest_image(branch.x, period.x, inverse_period.x), nearest_image(branch.y, period.y, inverse_period.y),
            nearest_image(branch.z, period.z, inverse_period.z)};
  }

  // How much faster the far end of `branch` moves than its near end, in the affine field.
  [[gnu::always_inline]] Vec3 affine_velocity_across(const Vec3& branch) const {
    return {rate.x * branch.x, rate.y * branch.y, rate.z * branch.z};
  }

  // The affine field's velocity at x (m/s).
  [[gnu::always_inline]] Vec3 affine_velocity_at(const Vec3& x) const {
    return origin_velocity + affine_velocity_across(x - origin);
  }

  // x moved into the cell, [origin, origin + period) on each periodic axis.
  Vec3 wrapped(const Vec3& x) const {
    Vec3 w = x;
    for (int a = 0; a < 3; ++a)
      if (period[a] > 0.0) {
        const double offset = x[a] - origin[a];
        w[a] = x[a] - period[a] * std::floor(offset * inverse_period[a]);
        if (w[a] >= origin[a] + period[a]) w[a] -= period[a];  // round-off at the upper face
      }
    return w;
  }
};

}  // namespace creepdem
