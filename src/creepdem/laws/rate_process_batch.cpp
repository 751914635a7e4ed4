// The Eyring slider over a batch of contacts, compiled as vector clones
// (simulation/vector_clones.hpp): the same bits on every CPU, more lanes where it has them.
// tests/test_rate_process.cpp checks the batch against the scalar path bit for bit.
#include "creepdem/laws/rate_process.hpp"
#include "creepdem/simulation/vector_clones.hpp"

namespace creepdem::laws {

CREEPDEM_VECTOR_CLONES
void apply_friction_batch(const EyringSlider& law, ContactState* const* states, const double* normal_force,
                          const double* /*tangential_speed*/, int count, double tangential_stiffness,
                          double time_step) {
  const double spring = tangential_stiffness * law.rate.rate_prefactor * time_step;
  double trial[slider_batch], force_scale[slider_batch], slip_rate[slider_batch];
  for (int c = 0; c < count; ++c) trial[c] = norm(states[c]->shear_force);
  for (int c = 0; c < count; ++c) {
    const SlowCreepStep quick = slow_creep_step(trial[c], normal_force[c], spring, law.rate);
    force_scale[c] = quick.force_scale;
    slip_rate[c] = quick.slip_rate;  // -1: not solved yet
  }
  for (int c = 0; c < count; ++c) {
    if (slip_rate[c] >= 0.0) continue;
    if (trial[c] == 0.0 || time_step <= 0.0) {  // nothing to relax, or no time to do it in
      slip_rate[c] = 0.0;
      continue;
    }
    const SliderSolution s = solve_slider_slip(trial[c], normal_force[c], tangential_stiffness, time_step, law.rate);
    force_scale[c] = s.force_scale;
    slip_rate[c] = s.slip_rate;
  }
  for (int c = 0; c < count; ++c) {
    ContactState& state = *states[c];
    state.shear_force *= force_scale[c];
    state.accumulated_slip += slip_rate[c] * time_step;
    state.sliding_speed = slip_rate[c];
  }
}

}  // namespace creepdem::laws
