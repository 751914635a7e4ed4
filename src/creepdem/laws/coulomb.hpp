#pragma once
// Rate-independent Coulomb friction: |Fs| <= mu Fn.
#include <cmath>

#include "creepdem/laws/contact_state.hpp"

namespace creepdem::laws {

struct Coulomb {
  double friction_coefficient;  // mu, dimensionless
};

// What a friction law needs to know about the contact this step.
struct FrictionInput {
  double normal_force;          // N, > 0
  double tangential_stiffness;  // N/m
  double time_step;             // s
  double tangential_speed = 0;  // m/s, relative tangential speed of the contact point this step
};

// The friction step over a batch of contacts; a law may specialise it to vectorise.
template <typename Law>
inline void apply_friction_batch(const Law& law, ContactState* const* states, const double* normal_force,
                                 const double* tangential_speed, int count, double tangential_stiffness,
                                 double time_step) {
  for (int c = 0; c < count; ++c)
    apply_friction(law, *states[c], {normal_force[c], tangential_stiffness, time_step, tangential_speed[c]});
}

// Caps the elastic trial shear force in `state` at mu Fn. The excess is frictional slip:
// slip = (|Fs_trial| - mu Fn) / ks, recorded with its rate. Returns true while sliding.
inline bool apply_friction(const Coulomb& law, ContactState& state, const FrictionInput& in) {
  const double limit = law.friction_coefficient * in.normal_force;
  const double trial_squared = norm_squared(state.shear_force);
  if (trial_squared <= limit * limit) {
    state.sliding_speed = 0.0;
    return false;
  }
  const double trial = std::sqrt(trial_squared);
  const double slip = (trial - limit) / in.tangential_stiffness;
  state.shear_force *= limit / trial;
  state.accumulated_slip += slip;
  state.sliding_speed = in.time_step > 0.0 ? slip / in.time_step : 0.0;
  return true;
}

}  // namespace creepdem::laws
