#pragma once
// Rate-and-state friction with ageing (Dieterich 1979, Ruina 1983), in the regularised form of
// Rice & Ben-Zion (1996) that holds down to zero slip rate:
//   mu = a asinh(v / (2 v0) exp(psi / a)),  psi = mu0 + b ln(v0 theta / Dc),
//   d theta / dt = 1 - v theta / Dc  (ageing: a contact at rest strengthens with log time),
// or the slip law, d theta / dt = -(v theta / Dc) ln(v theta / Dc) (no healing at rest).
// Where v >> v0 exp(-psi/a) this is mu0 + a ln(v/v0) + b ln(v0 theta/Dc). At fixed theta it is
// eq. (1)'s form mu = B asinh(v/A) with B = a and A = 2 v0 exp(-psi/a): the step solves the
// slip with the Eyring slider's implicit solver (a spring in series with the slider), then
// advances theta at the step's slip rate: the ageing law by backward Euler,
//   theta' = (theta + dt) / (1 + v dt / Dc),
// the slip law exactly for a constant v over the step, ln(v theta' / Dc) = ln(v theta / Dc)
// exp(-v dt / Dc); both positive and stable for any step. Theta is explicit in the slip solve,
// which is accurate while a step's slip is small against Dc (v dt << Dc).
#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <string_view>

#include "creepdem/laws/contact_state.hpp"
#include "creepdem/laws/coulomb.hpp"
#include "creepdem/laws/exponential.hpp"
#include "creepdem/laws/friction_lanes.hpp"
#include "creepdem/laws/law_keys.hpp"
#include "creepdem/laws/rate_process.hpp"

namespace creepdem::laws {

enum class StateEvolution { ageing, slip };

inline constexpr std::array rate_and_state_keys{
    LawKey{"contact.rs_reference_friction", "-", 0.5, 0.0, 10.0, false,
           "rate-and-state mu0: the friction coefficient in steady sliding at the reference speed"},
    LawKey{"contact.rs_direct_effect", "-", 0.010, 0.0, 1.0, true,
           "rate-and-state a: the jump of mu per e-fold rise of the slip rate (Marone 1998: ~0.01)"},
    LawKey{"contact.rs_evolution_effect", "-", 0.008, 0.0, 1.0, false,
           "rate-and-state b: mu's rise per e-fold of the state theta (b < a: velocity strengthening)"},
    LawKey{"contact.rs_reference_speed", "m/s", 1e-6, 0.0, key_unbounded, true,
           "rate-and-state v0: the reference slip rate"},
    LawKey{"contact.rs_critical_slip", "m", 1e-6, 0.0, key_unbounded, true,
           "rate-and-state Dc: the slip over which the state evolves to a new steady state"},
};

template <StateEvolution evolution>
struct RateAndStateLaw {
  double reference_friction;  // mu0, at v0 in steady state
  double direct_effect;       // a
  double evolution_effect;    // b
  double reference_speed;     // v0, m/s
  double critical_slip;       // Dc, m

  static constexpr std::string_view name = evolution == StateEvolution::ageing ? "rate_and_state" : "rate_and_state_slip";
  static constexpr std::string_view summary =
      evolution == StateEvolution::ageing
          ? "Dieterich-Ruina rate-and-state friction with the ageing law, regularised at v -> 0, implicit slip"
          : "Dieterich-Ruina rate-and-state friction with the slip law (no healing at rest), regularised, implicit slip";
  static constexpr std::array keys = rate_and_state_keys;
  static constexpr bool needs_tangential_speed = false;
  static constexpr bool thermally_activated = false;
  // Its clock is also in theta's ageing, which a rescaled slip rate alone would not follow.
  static constexpr bool accelerable = false;
  static constexpr std::string_view memory_column = "state_variable_s";  // theta

  static RateAndStateLaw from(const LawValues& values, double /*rate_time_scale*/) {
    return {values.real("contact.rs_reference_friction"), values.real("contact.rs_direct_effect"),
            values.real("contact.rs_evolution_effect"), values.real("contact.rs_reference_speed"),
            values.real("contact.rs_critical_slip")};
  }
  static std::string log_line(const LawValues& values) {
    const RateAndStateLaw law = from(values, 1.0);
    return fmt::format("rate and state ({} law): mu0 = {}, a = {}, b = {} (a - b = {:.4g}), v0 = {} m/s, Dc = {} m\n",
                       evolution == StateEvolution::ageing ? "ageing" : "slip", law.reference_friction, law.direct_effect, law.evolution_effect,
                       law.direct_effect - law.evolution_effect, law.reference_speed, law.critical_slip);
  }

  // A new contact's state: steady sliding at v0 (theta = Dc / v0), so that it starts at mu0.
  double initial_state() const { return critical_slip / reference_speed; }

  // A contact's theta from its memory: a new contact's (0) is initial_state().
  double state_of(double memory) const { return memory > 0.0 ? memory : initial_state(); }

  // The law at fixed theta as eq. (1)'s two numbers: B = a, A = 2 v0 exp(-psi / a). The
  // exponent is held to +-700 (A within 1e-304 to 1e304 of 2 v0: a contact beyond either is
  // stuck or free alike), where the inline exponential is exact to 2 ulp.
  RateProcess at_state(double theta) const {
    const double psi =
        reference_friction + evolution_effect * inline_log(reference_speed * theta / critical_slip);
    const double exponent = std::clamp(-psi / direct_effect, -700.0, 700.0);
    return {2.0 * reference_speed * inline_exp_pair(exponent).plus, direct_effect};
  }

  // Steady sliding at v: theta = Dc / v, the regularised mu (mu0 + (a - b) ln(v / v0) where
  // v >> v0 exp(-mu0/a)).
  double steady_friction(double speed) const {
    return mobilised_friction(at_state(critical_slip / speed), speed);
  }

  // Theta after a step of `time_step` at slip rate `speed`.
  double evolved_state(double theta, double speed, double time_step) const {
    if constexpr (evolution == StateEvolution::ageing) {
      return (theta + time_step) / (1.0 + speed * time_step / critical_slip);
    } else {
      if (!(speed > 0.0)) return theta;
      const double steady = critical_slip / speed;
      const double decay = inline_exp_pair(std::max(-speed * time_step / critical_slip, -700.0)).plus;
      return steady * inline_exp_pair(std::clamp(inline_log(theta / steady) * decay, -700.0, 700.0)).plus;
    }
  }
};

using RateAndState = RateAndStateLaw<StateEvolution::ageing>;
using RateAndStateSlip = RateAndStateLaw<StateEvolution::slip>;

// One contact's step: the slip at the state the step starts with, then the state aged.
template <StateEvolution evolution>
bool apply_friction(const RateAndStateLaw<evolution>& law, ContactState& state, const FrictionInput& in) {
  const double theta = law.state_of(state.friction_memory);
  const double trial = std::sqrt(norm_squared(state.shear_force));
  double slip_rate = 0.0;
  if (!slider_idle(trial, in.time_step)) {
    const SliderSolution s =
        solve_slider_slip(trial, in.normal_force, in.tangential_stiffness, in.time_step, law.at_state(theta));
    state.shear_force *= s.force_scale;
    slip_rate = s.slip_rate;
  }
  state.accumulated_slip += slip_rate * in.time_step;
  state.sliding_speed = slip_rate;
  state.friction_memory = law.evolved_state(theta, slip_rate, in.time_step);
  return slip_rate > 0.0;
}

// Over lanes: each contact's A from its theta (inline logarithm and exponential, which the pair
// loop's vector clones vectorise), the slider's lanes step, then the states aged. The same
// operations per contact as apply_friction: the same bits. Always inlined, so that the pair
// loop's vector clones compile it at their width (out of line it ran at the baseline's).
template <StateEvolution evolution>
[[gnu::always_inline]] inline void apply_friction_lanes(const RateAndStateLaw<evolution>& law, FrictionLanes& lanes,
                                                        double time_step) {
  double theta[contact_lanes], prefactor[contact_lanes];
  for (int c = 0; c < lanes.count; ++c) {
    theta[c] = law.state_of(lanes.friction_memory[c]);
    prefactor[c] = law.at_state(theta[c]).rate_prefactor;
  }
  slide_lanes(lanes, [&prefactor](int c) { return prefactor[c]; }, law.direct_effect, time_step);
  for (int c = 0; c < lanes.count; ++c)
    lanes.friction_memory[c] = law.evolved_state(theta[c], lanes.sliding_speed[c], time_step);
}

}  // namespace creepdem::laws
