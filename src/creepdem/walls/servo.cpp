#include "creepdem/walls/servo.hpp"

#include <algorithm>

namespace creepdem {

double servo_inward_speed(const Walls& walls, int axis, double target_stress, const ServoSettings& servo,
                          double time_step) {
  const double error = target_stress - walls.stress(axis);
  const double pair_stiffness =
      0.5 * (walls.loads.stiffness[wall_index(axis, 0)] + walls.loads.stiffness[wall_index(axis, 1)]);
  double speed;
  if (pair_stiffness > 0.0) {
    const double gain = servo.time_constant > 0.0 ? std::min(time_step / servo.time_constant, 1.0) : servo.gain_factor;
    speed = gain * walls.box.face_area(axis) * error / (pair_stiffness * time_step);
  } else {
    // No contact yet: close in (or open out) at the cap until contacts form.
    speed = error > 0.0 ? servo.max_speed : (error < 0.0 ? -servo.max_speed : 0.0);
  }
  return std::clamp(speed, -servo.max_speed, servo.max_speed);
}

double tilt_velocity_of(const CellShearControl& control, double shear_stress, double shear_stiffness, double height,
                        const ServoSettings& servo, double time_step, double time_in_stage) {
  switch (control.mode) {
    case ShearControl::fixed: return 0.0;
    case ShearControl::rate: {
      const double ramp = control.ramp_time > 0.0 ? std::min(1.0, time_in_stage / control.ramp_time) : 1.0;
      return control.rate * ramp * height;
    }
    case ShearControl::stress: break;
  }
  const double error = control.target_stress - shear_stress;
  double speed;
  if (shear_stiffness > 0.0) {
    const double gain = servo.time_constant > 0.0 ? std::min(time_step / servo.time_constant, 1.0) : servo.gain_factor;
    speed = gain * error / shear_stiffness * height / time_step;
  } else {
    speed = error > 0.0 ? servo.max_speed : (error < 0.0 ? -servo.max_speed : 0.0);
  }
  return std::clamp(speed, -servo.max_speed, servo.max_speed);
}

void apply_wall_controls(Walls& walls, const std::array<AxisControl, 3>& controls, const ServoSettings& servo,
                         double time_step, double time_in_stage) {
  // The platens first: a constant-volume lateral pair follows their speed of this step.
  for (int axis : {2, 0, 1}) {
    const AxisControl& control = controls[axis];
    switch (control.mode) {
      case WallControl::fixed:
        walls.set_inward_speed(axis, 0.0);
        break;
      case WallControl::velocity: {
        const double ramp = control.ramp_time > 0.0 ? std::min(1.0, time_in_stage / control.ramp_time) : 1.0;
        walls.set_inward_speed(axis, control.inward_speed * ramp);
        break;
      }
      case WallControl::stress:
      case WallControl::stress_ratio:
      case WallControl::mean_stress:
        walls.set_inward_speed(
            axis, servo_inward_speed(walls, axis, target_stress_of(control, walls.stress(2), time_in_stage),
                                                servo, time_step));
        break;
      case WallControl::constant_volume: {
        // dLx/Lx = dLy/Ly = -dLz/(2 Lz), each length shrinking by twice its walls' inward speed.
        const double platen = walls.velocity[wall_index(2, 0)];
        walls.set_inward_speed(axis, -0.5 * walls.box.length(axis) / walls.box.length(2) * platen);
        break;
      }
    }
  }
}

}  // namespace creepdem
