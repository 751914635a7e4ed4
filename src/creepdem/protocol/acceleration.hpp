#pragma once
// Automatic creep acceleration: the stage's rate_time_scale S chosen as it runs.
//
// With the Eyring slider, a quasi-static sample whose contacts slide S times faster at the
// same forces follows the same path S times sooner, so physical time = S x simulated time.
// That holds while the simulated motion stays quasi-static; the guard is its inertial number,
// I = |de1/dt_sim| d sqrt(rho / p) (GDR MiDi 2004), with de1/dt_sim = S x the physical axial
// strain rate. At each stop check the scale moves to the largest value that keeps I at its
// bound, growing at most e-fold per `growth_time` of simulated time (the sample needs time to
// take up each rise) and falling at once, down to 1, when the sample speeds up (tertiary
// creep), so an accelerating sample is run as it is. Before `start_time` of physical time the
// scale may fall but not rise: the stage's fastest creep, its first milliseconds, runs as it is.
#include <cmath>

namespace creepdem {

struct AccelerationSettings {
  bool automatic = false;
  double max_inertial_number = 2e-7;  // the guard's bound
  double growth_time = 1e-3;          // s of simulated time per e-fold rise of the scale
  double max_scale = 1e15;
  double start_time = 5e-3;  // s of physical time in the stage before the scale may rise
};

class AutoAcceleration {
 public:
  // Everything it carries from one check to the next (checkpoints).
  struct State {
    double scale = 1.0;
    double physical_rate = 0.0;  // 1/s, smoothed physical axial strain rate
    double last_strain = 0.0;
    bool started = false;
    double inertial_number = 0.0;  // the guard's value at the last check
  };

  // `inertial_length`: d_mean sqrt(rho) (m kg^1/2 m^-3/2), so that I = rate * it / sqrt(p).
  AutoAcceleration(const AccelerationSettings& settings, double inertial_length, double initial_scale);

  // At a check, `simulated_elapsed` seconds of simulated time (at the present scale) after the
  // previous one, with axial strain `strain` and mean stress `mean_stress` (Pa) now, at
  // `physical_time` (s) in the stage: updates the rate and the guard, and, if automatic, the
  // scale for the steps that follow.
  void check(double simulated_elapsed, double strain, double mean_stress, double physical_time);

  double scale() const { return state_.scale; }
  double inertial_number() const { return state_.inertial_number; }
  // Caps the scale for the next `simulated_span` seconds so that at most `physical_left`
  // seconds of physical time pass (a stage landing on its physical duration); never below 1.
  void cap_for(double physical_left, double simulated_span);

  const State& state() const { return state_; }
  void restore(const State& s) { state_ = s; }

 private:
  AccelerationSettings settings_;
  double inertial_length_;
  State state_;
};

}  // namespace creepdem
