// The Eyring slider over a batch of contacts, compiled three times: for AVX-512, AVX2 and
// the x86-64 baseline (SSE2), the one used chosen at load time by what the CPU has. The three
// run the same IEEE operations, only more lanes at once: no FMA (not enabled by these
// targets, and -ffp-contract=off under -std=c++20), no reassociation, so the bits are the same
// whichever runs (the build machine does not matter; tests/test_rate_process.cpp checks the
// batch against the scalar path bit for bit).
#include "creepdem/laws/rate_process.hpp"

#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
#define CREEPDEM_VECTOR_CLONES __attribute__((target_clones("avx512f", "avx2", "default")))
#else
#define CREEPDEM_VECTOR_CLONES
#endif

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
