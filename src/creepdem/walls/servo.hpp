#pragma once
// Boundary control per pair of opposite walls: fixed, given velocity, or stress servo to a
// target of its own, or (lateral walls) to a target that follows the axial stress: a fixed
// ratio sigma_lateral = K sigma_axial (anisotropic consolidation), or the lateral stress that
// keeps the mean stress p = (2 sigma_lateral + sigma_axial) / 3 at its target; or (lateral
// walls) at the speed that keeps the box's volume as the platens move (undrained-like
// shearing of a dry sample).
#include <array>
#include <cmath>
#include <memory>
#include <numbers>
#include <string_view>

#include "creepdem/walls/stress_schedule.hpp"
#include "creepdem/walls/walls.hpp"

namespace creepdem {

enum class WallControl { fixed, velocity, stress, stress_ratio, mean_stress, constant_volume };

struct AxisControl {
  WallControl mode = WallControl::fixed;
  double target_stress = 0.0;  // Pa, for stress control; the mean stress p for mean_stress
  double inward_speed = 0.0;   // m/s each wall, compression positive, for velocity control
  double ramp_time = 0.0;      // s, velocity rises linearly from 0 over this time
  double stress_ratio = 1.0;   // K = sigma_lateral / sigma_axial, for stress_ratio
  // A stress target that varies in time (stress control): target_stress + stress_rate t +
  // stress_amplitude sin(2 pi t / stress_period), t the simulated time in the stage.
  double stress_rate = 0.0;       // Pa/s
  double stress_amplitude = 0.0;  // Pa
  double stress_period = 1.0;     // s
  // Or a table of times and stresses (stress control), in place of target_stress and the above.
  std::shared_ptr<const StressSchedule> schedule = nullptr;
};

// True for the controls that servo the walls to a stress.
inline bool stress_controlled(const AxisControl& control) {
  return control.mode == WallControl::stress || control.mode == WallControl::stress_ratio ||
         control.mode == WallControl::mean_stress;
}

// The stress a stress-controlled axis aims at (Pa), given the axial stress now and the time
// in the stage (s).
inline double target_stress_of(const AxisControl& control, double axial_stress, double time_in_stage) {
  switch (control.mode) {
    case WallControl::stress_ratio: return control.stress_ratio * axial_stress;
    case WallControl::mean_stress: return 1.5 * control.target_stress - 0.5 * axial_stress;
    default: break;
  }
  if (control.schedule) return control.schedule->at(time_in_stage);
  double target = control.target_stress;
  if (control.stress_rate != 0.0) target += control.stress_rate * time_in_stage;
  if (control.stress_amplitude != 0.0)
    target += control.stress_amplitude * std::sin(2.0 * std::numbers::pi * time_in_stage / control.stress_period);
  return target;
}

// Simple shear of a periodic cell (its tilt), per stage: held, at a shear strain rate, or servo
// to a shear stress.
enum class ShearControl { fixed, rate, stress };

struct CellShearControl {
  ShearControl mode = ShearControl::fixed;
  double rate = 0.0;           // 1/s, d gamma / dt, gamma = tilt / Lz
  double ramp_time = 0.0;      // s, the rate rises linearly from 0 over this time
  double target_stress = 0.0;  // Pa, tau = -sigma_xz (compression positive)
};

struct ServoSettings {
  double gain_factor = 0.5;   // alpha_servo: fraction of the stress error removed per step
  double max_speed = 0.2;     // m/s, cap on a servo wall's speed
  double time_constant = 0.0;  // s; > 0: the gain is time_step / time_constant (at most 1) instead
};

// PFC-style servo: v = G (sigma_target - sigma), G = alpha A / (K dt), K the wall pair's mean
// contact stiffness, so a wall removes the fraction alpha of its stress error each step.
double servo_inward_speed(const Walls& walls, int axis, double target_stress, const ServoSettings& servo,
                          double time_step);

// The tilt's velocity (m/s) for this step: the servo moves the tilt by the fraction of the
// stress error the walls' servo removes, gamma changing by gain (tau* - tau) / G per step, G the
// cell's affine shear stiffness (Pa), `height` its Lz; capped at servo.max_speed.
double tilt_velocity_of(const CellShearControl& control, double shear_stress, double shear_stiffness, double height,
                        const ServoSettings& servo, double time_step, double time_in_stage);

// Sets every wall's velocity for this step from its axis control.
void apply_wall_controls(Walls& walls, const std::array<AxisControl, 3>& controls, const ServoSettings& servo,
                         double time_step, double time_in_stage);

}  // namespace creepdem
