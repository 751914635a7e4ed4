// The Eyring slider over lanes of contacts, compiled as vector clones
// (platform/vector_clones.hpp): the same bits on every CPU, more lanes where it has them.
// tests/test_rate_process.cpp checks the lanes against the one-contact path bit for bit.
#include "creepdem/laws/rate_process.hpp"
#include "creepdem/platform/vector_clones.hpp"

namespace creepdem::laws {

CREEPDEM_VECTOR_CLONES
void apply_friction_lanes(const EyringSlider& law, FrictionLanes& lanes, double tangential_stiffness,
                          double time_step) {
  const int count = lanes.count;
  const double spring = tangential_stiffness * law.rate.rate_prefactor * time_step;
  double trial[contact_lanes], force_scale[contact_lanes], slip_rate[contact_lanes];
  for (int c = 0; c < count; ++c) {
    const double x = lanes.shear_x[c], y = lanes.shear_y[c], z = lanes.shear_z[c];
    trial[c] = std::sqrt(x * x + y * y + z * z);
  }
  int unsolved = 0;
  for (int c = 0; c < count; ++c) {
    const SlowCreepStep quick = slow_creep_step(trial[c], lanes.normal_force[c], spring, law.rate);
    force_scale[c] = quick.force_scale;
    slip_rate[c] = quick.slip_rate;  // -1: not solved yet
    unsolved += quick.solved ? 0 : 1;
  }
  // Most sets of lanes have no contact left (0.7% of contacts are): no scan for them.
  const int scanned = unsolved > 0 ? count : 0;
  for (int c = 0; c < scanned; ++c) {
    if (slip_rate[c] >= 0.0) continue;
    if (slider_idle(trial[c], time_step)) {
      slip_rate[c] = 0.0;
      continue;
    }
    const SliderSolution s =
        newton_slider_slip(trial[c], lanes.normal_force[c], tangential_stiffness, time_step, law.rate);
    force_scale[c] = s.force_scale;
    slip_rate[c] = s.slip_rate;
  }
  for (int c = 0; c < count; ++c) {
    lanes.shear_x[c] *= force_scale[c];
    lanes.shear_y[c] *= force_scale[c];
    lanes.shear_z[c] *= force_scale[c];
    lanes.accumulated_slip[c] += slip_rate[c] * time_step;
    lanes.sliding_speed[c] = slip_rate[c];
  }
}

}  // namespace creepdem::laws
