#pragma once
// Rate-independent Coulomb friction: |Fs| <= mu Fn.
#include <array>
#include <cmath>
#include <string>
#include <string_view>

#include "creepdem/laws/contact_state.hpp"
#include "creepdem/laws/friction_lanes.hpp"
#include "creepdem/laws/law_keys.hpp"

namespace creepdem::laws {

struct Coulomb {
  double friction_coefficient;  // mu, dimensionless

  // What the law says of itself (laws/registry.hpp lists the friction laws).
  static constexpr std::string_view name = "coulomb";
  static constexpr std::string_view summary = "|Fs| <= mu * Fn, constant mu";
  static constexpr std::array keys{
      LawKey{"contact.friction_coefficient", "-", 0.5, 0.0, 10.0, false, "Coulomb mu of sphere-sphere contacts"}};
  static constexpr bool needs_tangential_speed = false;  // FrictionInput::tangential_speed, FrictionLanes'
  // final_contacts.csv's name for ContactState::friction_memory (unused by this law: 0).
  static constexpr std::string_view memory_column = "friction_memory";
  static constexpr bool thermally_activated = false;     // reads T and dF, which stages may change
  static constexpr bool accelerable = false;             // a slip rate that stage.rate_time_scale may scale

  static Coulomb from(const LawValues& values, double /*rate_time_scale*/) {
    return {values.real("contact.friction_coefficient")};
  }
  static std::string log_line(const LawValues&) { return {}; }
};

// What a friction law needs to know about the contact this step.
struct FrictionInput {
  double normal_force;          // N, > 0
  double tangential_stiffness;  // N/m
  double time_step;             // s
  double tangential_speed = 0;  // m/s, relative tangential speed of the contact point this step
};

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
  // A spring without stiffness (Mindlin's at zero overlap) holds no displacement to slip.
  const double slip = in.tangential_stiffness > 0.0 ? (trial - limit) / in.tangential_stiffness : 0.0;
  state.shear_force *= limit / trial;
  state.accumulated_slip += slip;
  state.sliding_speed = in.time_step > 0.0 ? slip / in.time_step : 0.0;
  return true;
}

// Coulomb's cap over lanes, mu of contact c from `friction_of(c)`. The test is a loop the
// compiler vectorises; the square root and divisions are left to the few sliding contacts (in
// a dense sample at rest, ~1 in 700), which the one-contact form caps one by one: the same
// operations, so the same bits as apply_friction on every contact.
template <typename FrictionOf>
inline void coulomb_cap_lanes(FrictionLanes& lanes, FrictionOf friction_of, double time_step) {
  // The first pass marks a sliding lane with a speed of 1 (set in the second), and counts them:
  // with a bool array or a constant 0 stored (which g++ turns into a memset), it stayed scalar.
  int sliding_count = 0;
  for (int c = 0; c < lanes.count; ++c) {
    const double limit = friction_of(c) * lanes.normal_force[c];
    const double x = lanes.shear_x[c], y = lanes.shear_y[c], z = lanes.shear_z[c];
    const bool sliding = !(x * x + y * y + z * z <= limit * limit);
    lanes.sliding_speed[c] = sliding ? 1.0 : 0.0;
    sliding_count += sliding ? 1 : 0;
  }
  if (sliding_count == 0) return;
  for (int c = 0; c < lanes.count; ++c) {
    if (lanes.sliding_speed[c] == 0.0) continue;
    ContactState state = lanes.state(c);
    apply_friction(Coulomb{friction_of(c)}, state, {lanes.normal_force[c], lanes.tangential_stiffness[c], time_step});
    lanes.load(c, state);
    lanes.sliding_speed[c] = state.sliding_speed;
  }
}

inline void apply_friction_lanes(const Coulomb& law, FrictionLanes& lanes, double time_step) {
  coulomb_cap_lanes(lanes, [mu = law.friction_coefficient](int) { return mu; }, time_step);
}

}  // namespace creepdem::laws
