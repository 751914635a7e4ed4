// The Eyring slider over lanes of contacts, compiled as vector clones
// (platform/vector_clones.hpp): the same bits on every CPU, more lanes where it has them.
// tests/test_rate_process.cpp checks the lanes against the one-contact path bit for bit.
#include "creepdem/laws/rate_process.hpp"
#include "creepdem/platform/vector_clones.hpp"

namespace creepdem::laws {

CREEPDEM_VECTOR_CLONES
void apply_friction_lanes(const EyringSlider& law, FrictionLanes& lanes, double time_step) {
  const double prefactor = law.rate.rate_prefactor;
  slide_lanes(lanes, [prefactor](int) { return prefactor; }, law.rate.friction_scale, time_step);
}

}  // namespace creepdem::laws
