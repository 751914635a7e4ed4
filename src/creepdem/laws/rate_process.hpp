#pragma once
// Rate-process (Eyring) contact friction, eq. (1) of Kwok & Bolton (2010):
//   sdot = A sinh(mu / B),  A = lambda (2kT/h) exp(-dF/RT),  B = 2kT n1 / lambda.
// Two ways to apply it: an elastic spring in series with an Eyring slider (implicit slip), or
// the paper's Coulomb cap with mu(sdot) from the previous step.
#include <fmt/format.h>

#include <array>
#include <cmath>
#include <string>
#include <string_view>

#include "creepdem/laws/contact_state.hpp"
#include "creepdem/laws/coulomb.hpp"
#include "creepdem/laws/exponential.hpp"
#include "creepdem/laws/law_keys.hpp"
#include "creepdem/laws/physical_constants.hpp"

namespace creepdem::laws {

// Physical inputs of eq. (1); the defaults are the paper's.
struct RateProcessInputs {
  double temperature = 293.0;          // T, K
  double flow_unit = 2.8e-10;          // lambda, m
  double bonds_per_newton = 1e9;       // n1, 1/N
  double activation_energy = 105e3;    // dF, J/mol
};

// Their keys, shared by every law of eq. (1). Stages may change T and dF (stage.temperature,
// stage.activation_energy), which set these keys' values from that stage on.
inline constexpr std::string_view temperature_key = "contact.temperature";
inline constexpr std::string_view activation_energy_key = "contact.activation_energy";
inline constexpr std::array rate_process_keys{
    LawKey{temperature_key, "K", RateProcessInputs{}.temperature, 0.0, key_unbounded, true,
           "absolute temperature T of eq. (1)"},
    LawKey{"contact.flow_unit", "m", RateProcessInputs{}.flow_unit, 0.0, key_unbounded, true,
           "flow unit lambda of eq. (1): distance between equilibrium positions"},
    LawKey{"contact.bonds_per_newton", "1/N", RateProcessInputs{}.bonds_per_newton, 0.0, key_unbounded, true,
           "n1 of eq. (1): bonds per newton of normal force"},
    LawKey{activation_energy_key, "J/mol", RateProcessInputs{}.activation_energy, 0.0, key_unbounded, true,
           "activation energy dF of eq. (1), in J/mol (105 kJ/mol = 105e3)"},
};

inline RateProcessInputs rate_inputs_of(const LawValues& values) {
  return {values.real(temperature_key), values.real("contact.flow_unit"), values.real("contact.bonds_per_newton"),
          values.real(activation_energy_key)};
}
inline void set_rate_inputs(LawValues& values, const RateProcessInputs& in) {
  values.set(temperature_key, in.temperature);
  values.set("contact.flow_unit", in.flow_unit);
  values.set("contact.bonds_per_newton", in.bonds_per_newton);
  values.set(activation_energy_key, in.activation_energy);
}

// The two numbers eq. (1) reduces to.
struct RateProcess {
  double rate_prefactor;  // A, m/s
  double friction_scale;  // B, dimensionless

  static RateProcess from(const RateProcessInputs& in, const constants::PhysicalConstants& c = constants::codata) {
    const double thermal_energy = c.boltzmann * in.temperature;
    return {in.flow_unit * 2.0 * thermal_energy / c.planck *
                std::exp(-in.activation_energy / (c.gas_constant * in.temperature)),
            2.0 * thermal_energy * in.bonds_per_newton / in.flow_unit};
  }
};

// Eq. (1)'s inputs and what they give, for the run log.
inline std::string rate_process_log_line(const LawValues& values) {
  const RateProcessInputs in = rate_inputs_of(values);
  const RateProcess rate = RateProcess::from(in);
  return fmt::format(
      "rate process: T = {} K, lambda = {} m, n1 = {} /N, dF = {} J/mol -> A = {:.4g} m/s, B = {:.5g} "
      "(1/B = {:.4g}), v0 = lambda kT/h = {:.4g} m/s\n",
      in.temperature, in.flow_unit, in.bonds_per_newton, in.activation_energy, rate.rate_prefactor,
      rate.friction_scale, 1.0 / rate.friction_scale,
      in.flow_unit * constants::boltzmann * in.temperature / constants::planck);
}

// Eq. (1) from the keys' values, its slip rate at given forces `rate_time_scale` times faster
// (creep acceleration; multiplying A by 1 changes no bit).
inline RateProcess rate_process_of(const LawValues& values, double rate_time_scale) {
  RateProcess law = RateProcess::from(rate_inputs_of(values));
  law.rate_prefactor *= rate_time_scale;
  return law;
}

// Sliding speed at mobilised friction mu (m/s). For mu/B beyond ~700 sinh would overflow;
// use log_sliding_speed there.
inline double sliding_speed(const RateProcess& law, double mu) { return law.rate_prefactor * std::sinh(mu / law.friction_scale); }

// ln(sdot), finite for any mu > 0: ln A + x + ln((1 - e^{-2x})/2) with x = mu/B.
inline double log_sliding_speed(const RateProcess& law, double mu) {
  const double x = mu / law.friction_scale;
  return std::log(law.rate_prefactor) + x + std::log(-std::expm1(-2.0 * x) / 2.0);
}

// Inverse of eq. (1): mu = B asinh(sdot / A). For sdot >> A this is eq. (2).
inline double mobilised_friction(const RateProcess& law, double speed) {
  return law.friction_scale * std::asinh(speed / law.rate_prefactor);
}

// ---- Eyring slider: spring ks in series with a slider of rate A sinh(|Fs|/(B Fn)). ----
struct EyringSlider {
  RateProcess rate;

  static constexpr std::string_view name = "rate_process";
  static constexpr std::string_view summary =
      "Eyring slider: spring in series with slip rate A sinh(|Fs|/(B Fn)), implicit";
  static constexpr std::array keys = rate_process_keys;
  static constexpr bool needs_tangential_speed = false;
  static constexpr std::string_view memory_column = "friction_memory";  // unused: 0
  static constexpr bool thermally_activated = true;
  static constexpr bool accelerable = true;  // its slip rate sets the pace of creep

  static EyringSlider from(const LawValues& values, double rate_time_scale) {
    return {rate_process_of(values, rate_time_scale)};
  }
  static std::string log_line(const LawValues& values) { return rate_process_log_line(values); }
};

// Backward Euler on the slip: find ds >= 0 with |Fs_trial| - ks ds = B Fn asinh(ds / (A dt)).
// In u = asinh(ds/(A dt)): h(u) = T - ks A dt sinh(u) - B Fn u, decreasing and concave for
// u > 0, so Newton started right of the root descends to it monotonically. Both
// T/(B Fn) and asinh(T/(ks A dt)) are right of the root; the start is the smaller, which
// also keeps sinh from overflowing. In slow creep the first bound is within round-off of the
// root and one step suffices.
struct SliderSolution {
  double force_scale;  // |Fs| after the step over |Fs_trial|
  double slip_rate;    // ds/dt, m/s
  int iterations;      // Newton steps taken
};

// Newton's error after a step of size s is at most |h''/(2h')| s^2 <= s^2/2 (sinh < cosh),
// so a step below 1e-7 leaves an error below 5e-15 in u: converged.
inline constexpr double slider_converged_step = 1e-7;

// The step without iterations, where most contacts are: near u0 = T/(B Fn), whose sinh and
// cosh it takes once. Put p = ks A dt sinh(u0), r = ks A dt cosh(u0), q = r + B Fn. Since
// T = B Fn u0, the root u0 + d solves p cosh d + r sinh d + B Fn d = 0, that is
// p + q d + p d^2/2 + r d^3/6 + ... = 0, so d = -p/q to within (1/2 + 1/6) |d|^3 (as p < q).
// Within |d| <= slow_creep_reach = 1e-5 that is 7e-16 in u, below Newton's own stop (5e-15
// in u, below): the two agree to round-off. |Fs| = B Fn (u0 + d) = T + B Fn d, and the slip
// rate is A sinh(u0 + d) = A (sinh(u0) (1 + d^2/2) + cosh(u0) d (1 + d^2/6)), the series'
// next terms below 1e-20 of it. While the platens move, this leaves 0.7% of the contacts to
// Newton (4% when d was held to 1e-7 and 1/q expanded in ks A dt cosh(u0) / (B Fn)).
// Branch-free (selects, bitwise &), so a loop of these vectorises. `solved` is false where
// Newton must go on (or T = 0); force_scale and slip_rate are then 1 and -1.
inline constexpr double slow_creep_reach = 1e-5;

struct SlowCreepStep {
  bool solved;
  double force_scale, slip_rate;
};

inline SlowCreepStep slow_creep_step(double trial, double normal_force, double spring, const RateProcess& rate) {
  const double b_fn = rate.friction_scale * normal_force;
  // One division gives both 1/T and 1/(B Fn).
  const double inverse_product = 1.0 / (trial * b_fn);
  const double inverse_trial = b_fn * inverse_product, inverse_b_fn = trial * inverse_product;
  // Beyond 700 sinh would overflow; such a contact is no slow creeper anyway.
  const double u0 = trial * inverse_b_fn;
  const double u = u0 < 700.0 ? u0 : 700.0;
  // exp(u) and exp(-u) from one series; sinh and cosh need no division.
  const HyperbolicPair hyperbolic = inline_sinh_cosh(u);
  const double sinh_u = hyperbolic.sinh, cosh_u = hyperbolic.cosh;
  const double p = spring * sinh_u, r = spring * cosh_u;
  const double d = -p / (r + b_fn);
  const bool solved = (trial > 0.0) & (b_fn > 0.0) & (u0 < 700.0) & (std::abs(d) <= slow_creep_reach);
  const double d2 = d * d;
  const double slip_rate = rate.rate_prefactor * (sinh_u * (1.0 + 0.5 * d2) + cosh_u * d * (1.0 + d2 * (1.0 / 6.0)));
  return {solved, solved ? 1.0 + b_fn * d * inverse_trial : 1.0, solved ? slip_rate : -1.0};
}

// Newton's method from its start, for a contact the slow-creep step did not solve (the lanes
// call it directly: they have tried that step already).
inline SliderSolution newton_slider_slip(double trial, double normal_force, double tangential_stiffness,
                                         double time_step, const RateProcess& rate) {
  const double a = rate.rate_prefactor;
  const double b_fn = rate.friction_scale * normal_force;
  // No normal force (a pair whose overlap rounds to 0): a slider without strength slips the
  // whole elastic shear at once (and the forms below would give 0 x inf).
  if (!(b_fn > 0.0)) return {0.0, tangential_stiffness > 0.0 ? trial / (tangential_stiffness * time_step) : 0.0, 0};
  const double spring = tangential_stiffness * a * time_step;  // ks A dt, N
  const double inverse_product = 1.0 / (trial * b_fn);
  const double inverse_trial = b_fn * inverse_product;
  double u = trial * (trial * inverse_product);  // T/(B Fn), rounded as in slow_creep_step
  double sinh_u = 0.0, cosh_u = 0.0;
  const auto hyperbolic_at = [&](double value) {
    const HyperbolicPair hyperbolic = inline_sinh_cosh(value);
    sinh_u = hyperbolic.sinh;
    cosh_u = hyperbolic.cosh;
  };
  hyperbolic_at(std::min(u, 700.0));  // the clipped value still shows when the second bound is lower
  if (spring * sinh_u > trial) {      // past asinh(T/spring): start there instead
    u = std::asinh(trial / spring);
    hyperbolic_at(u);
  }
  for (int iterations = 1;; ++iterations) {
    const double h = trial - spring * sinh_u - b_fn * u;
    const double step = h / (spring * cosh_u + b_fn);  // <= 0 right of the root
    if (std::abs(step) <= slider_converged_step || iterations == 100) {
      u = std::max(u + step, 0.0);
      const double slip_rate = std::max(a * (sinh_u + step * cosh_u), 0.0);
      return {b_fn * u * inverse_trial, slip_rate, iterations};
    }
    u += step;
    hyperbolic_at(u);
  }
}

// The slider's step for one contact: the slow-creep step where it holds, Newton's method otherwise.
inline SliderSolution solve_slider_slip(double trial, double normal_force, double tangential_stiffness,
                                        double time_step, const RateProcess& rate) {
  const double spring = tangential_stiffness * rate.rate_prefactor * time_step;  // ks A dt, N
  const SlowCreepStep quick = slow_creep_step(trial, normal_force, spring, rate);
  if (quick.solved) return {quick.force_scale, quick.slip_rate, 1};
  return newton_slider_slip(trial, normal_force, tangential_stiffness, time_step, rate);
}

// A slider with no shear force has nothing to relax, and in no time it cannot: it stays.
[[gnu::always_inline]] inline bool slider_idle(double trial, double time_step) {
  return trial == 0.0 || time_step <= 0.0;
}

// Below this many contacts left in a set of lanes, Newton's method takes them one by one.
inline constexpr int newton_lanes_from = 4;

// Newton's method over the contacts the one-step solution left, side by side: packed into
// arrays, each round a loop of plain arithmetic over all of them, a contact frozen once it has
// converged. The same operations per contact as newton_slider_slip (its start, its stop, its
// cap of 100 steps), so the same bits; only the start's asinh, where it is needed, is libm's,
// one contact at a time.
struct NewtonLanes {
  int count = 0;
  int contact[contact_lanes];  // which of the friction lanes
  double trial[contact_lanes], b_fn[contact_lanes], spring[contact_lanes], prefactor[contact_lanes];
  double u[contact_lanes], sinh_u[contact_lanes], cosh_u[contact_lanes], inverse_trial[contact_lanes];
  double force_scale[contact_lanes], slip_rate[contact_lanes];

  void add(int c, double trial_force, double friction_force, double stiffness, double rate_prefactor,
           double time_step) {
    contact[count] = c;
    trial[count] = trial_force;
    b_fn[count] = friction_force;
    spring[count] = stiffness * rate_prefactor * time_step;  // as newton_slider_slip's
    prefactor[count] = rate_prefactor;
    ++count;
  }
  void solve();
};

// A contact is still iterating while its slip rate is unset (-1; a solution's is >= 0).
[[gnu::always_inline]] inline void NewtonLanes::solve() {
  const int n = count;
  int starts_from_asinh = 0;
  for (int k = 0; k < n; ++k) {
    const double inverse_product = 1.0 / (trial[k] * b_fn[k]);
    inverse_trial[k] = b_fn[k] * inverse_product;
    u[k] = trial[k] * (trial[k] * inverse_product);
    const HyperbolicPair hyperbolic = inline_sinh_cosh(std::min(u[k], 700.0));
    sinh_u[k] = hyperbolic.sinh;
    cosh_u[k] = hyperbolic.cosh;
    starts_from_asinh += spring[k] * sinh_u[k] > trial[k] ? 1 : 0;
    force_scale[k] = 1.0;
    slip_rate[k] = -1.0;
  }
  for (int k = 0; k < (starts_from_asinh > 0 ? n : 0); ++k) {
    if (!(spring[k] * sinh_u[k] > trial[k])) continue;  // past asinh(T/spring): start there instead
    u[k] = std::asinh(trial[k] / spring[k]);
    const HyperbolicPair hyperbolic = inline_sinh_cosh(u[k]);
    sinh_u[k] = hyperbolic.sinh;
    cosh_u[k] = hyperbolic.cosh;
  }
  for (int iterations = 1;; ++iterations) {
    const bool last = iterations == 100;
    int left = 0;
    for (int k = 0; k < n; ++k) {
      const double h = trial[k] - spring[k] * sinh_u[k] - b_fn[k] * u[k];
      const double step = h / (spring[k] * cosh_u[k] + b_fn[k]);
      const bool active = slip_rate[k] < 0.0;
      const bool done = (std::abs(step) <= slider_converged_step) | last;
      const double next = u[k] + step;
      const double scale = b_fn[k] * std::max(next, 0.0) * inverse_trial[k];
      const double rate = std::max(prefactor[k] * (sinh_u[k] + step * cosh_u[k]), 0.0);
      force_scale[k] = active & done ? scale : force_scale[k];
      slip_rate[k] = active & done ? rate : slip_rate[k];
      u[k] = active & !done ? next : u[k];
      left += active & !done ? 1 : 0;
    }
    if (left == 0) return;
    for (int k = 0; k < n; ++k) {
      const HyperbolicPair hyperbolic = inline_sinh_cosh(u[k]);
      const bool active = slip_rate[k] < 0.0;
      sinh_u[k] = active ? hyperbolic.sinh : sinh_u[k];
      cosh_u[k] = active ? hyperbolic.cosh : cosh_u[k];
    }
  }
}

// The slider's step over lanes, with A of contact c from `prefactor_of(c)` and B shared: the
// one-step solution in a loop of plain arithmetic the compiler vectorises, Newton's method over
// the contacts it leaves (NewtonLanes), then the shear force scaled and the slip and its rate
// stored. The same operations per contact as solve_slider_slip, so the same bits.
template <typename PrefactorOf>
[[gnu::always_inline]] inline void slide_lanes(FrictionLanes& lanes, PrefactorOf prefactor_of, double friction_scale,
                                               double time_step) {
  const int count = lanes.count;
  double trial[contact_lanes], force_scale[contact_lanes], slip_rate[contact_lanes];
  for (int c = 0; c < count; ++c) {
    const double x = lanes.shear_x[c], y = lanes.shear_y[c], z = lanes.shear_z[c];
    trial[c] = std::sqrt(x * x + y * y + z * z);
  }
  int unsolved = 0;
  for (int c = 0; c < count; ++c) {
    const RateProcess rate{prefactor_of(c), friction_scale};
    const double spring = lanes.tangential_stiffness[c] * rate.rate_prefactor * time_step;  // as solve_slider_slip's
    const SlowCreepStep quick = slow_creep_step(trial[c], lanes.normal_force[c], spring, rate);
    force_scale[c] = quick.force_scale;
    slip_rate[c] = quick.slip_rate;  // -1: not solved yet
    unsolved += quick.solved ? 0 : 1;
  }
  // Most sets of lanes have no contact left at the paper's pace (0.7% of the slider's contacts
  // are): no scan for them; the few of brute force go one by one, accelerated creep's many
  // side by side.
  if (unsolved > 0) {
    const bool one_by_one = unsolved < newton_lanes_from;
    NewtonLanes newton;
    for (int c = 0; c < count; ++c) {
      if (slip_rate[c] >= 0.0) continue;
      const double b_fn = friction_scale * lanes.normal_force[c];
      if (slider_idle(trial[c], time_step)) {
        slip_rate[c] = 0.0;
      } else if (one_by_one || !(b_fn > 0.0)) {  // no strength: newton_slider_slip's first case
        const SliderSolution one = newton_slider_slip(trial[c], lanes.normal_force[c], lanes.tangential_stiffness[c],
                                                      time_step, {prefactor_of(c), friction_scale});
        force_scale[c] = one.force_scale;
        slip_rate[c] = one.slip_rate;
      } else {
        newton.add(c, trial[c], b_fn, lanes.tangential_stiffness[c], prefactor_of(c), time_step);
      }
    }
    newton.solve();
    for (int k = 0; k < newton.count; ++k) {
      force_scale[newton.contact[k]] = newton.force_scale[k];
      slip_rate[newton.contact[k]] = newton.slip_rate[k];
    }
  }
  for (int c = 0; c < count; ++c) {
    lanes.shear_x[c] *= force_scale[c];
    lanes.shear_y[c] *= force_scale[c];
    lanes.shear_z[c] *= force_scale[c];
    lanes.accumulated_slip[c] += slip_rate[c] * time_step;
    lanes.sliding_speed[c] = slip_rate[c];
  }
}

inline bool apply_friction(const EyringSlider& law, ContactState& state, const FrictionInput& in) {
  const double trial = std::sqrt(norm_squared(state.shear_force));
  if (slider_idle(trial, in.time_step)) return false;
  const SliderSolution s = solve_slider_slip(trial, in.normal_force, in.tangential_stiffness, in.time_step, law.rate);
  state.shear_force *= s.force_scale;
  state.accumulated_slip += s.slip_rate * in.time_step;
  state.sliding_speed = s.slip_rate;
  return s.slip_rate > 0.0;
}

// The slider over lanes. Most contacts creep slowly and take the one-step solution; that part
// is a loop of plain arithmetic (inline exp, selects), which the compiler vectorises. Contacts
// outside it are solved one by one by newton_slider_slip. Defined in rate_process_lanes.cpp,
// compiled for several vector widths and picked at run time.
void apply_friction_lanes(const EyringSlider& law, FrictionLanes& lanes, double time_step);

// ---- Paper mode: Coulomb cap with mu(sdot), sdot the contact's tangential speed last step. ----
struct RateProcessPaper {
  RateProcess rate;
  double initial_friction_coefficient;  // mu of a contact that has not slid yet

  static constexpr std::string_view name = "rate_process_paper";
  static constexpr std::string_view summary =
      "paper mode: |Fs| <= mu(sdot) Fn, mu = B asinh(sdot/A) from last step's sdot";
  static constexpr std::array keys{
      rate_process_keys[0], rate_process_keys[1], rate_process_keys[2], rate_process_keys[3],
      LawKey{"contact.initial_friction_coefficient", "-", 0.0, 0.0, 10.0, false,
             "mu of a contact that has not slid yet (Fig. 5: 0, 0.5, 0.9)"}};
  static constexpr bool needs_tangential_speed = true;  // mu from last step's speed
  static constexpr std::string_view memory_column = "tangential_speed_m_per_s";  // last step's
  static constexpr bool thermally_activated = true;
  static constexpr bool accelerable = false;  // slides at the pace of the dynamics

  static RateProcessPaper from(const LawValues& values, double rate_time_scale) {
    return {rate_process_of(values, rate_time_scale), values.real("contact.initial_friction_coefficient")};
  }
  static std::string log_line(const LawValues& values) { return rate_process_log_line(values); }
};

// Paper mode's coefficient: mu(sdot) at last step's tangential speed once the contact has slid,
// the initial coefficient before.
[[gnu::always_inline]] inline double paper_friction_coefficient(const RateProcessPaper& law, double accumulated_slip,
                                                                 double tangential_speed) {
  return accumulated_slip > 0.0 ? mobilised_friction(law.rate, tangential_speed) : law.initial_friction_coefficient;
}

inline bool apply_friction(const RateProcessPaper& law, ContactState& state, const FrictionInput& in) {
  const double mu = paper_friction_coefficient(law, state.accumulated_slip, state.friction_memory);
  state.friction_memory = in.tangential_speed;
  return apply_friction(Coulomb{mu}, state, in);
}

// Paper mode over lanes: mu from last step's speed (libm's asinh, in a loop of its own), then
// Coulomb's cap.
inline void apply_friction_lanes(const RateProcessPaper& law, FrictionLanes& lanes, double time_step) {
  double friction[contact_lanes];
  for (int c = 0; c < lanes.count; ++c)
    friction[c] = paper_friction_coefficient(law, lanes.accumulated_slip[c], lanes.friction_memory[c]);
  for (int c = 0; c < lanes.count; ++c) lanes.friction_memory[c] = lanes.current_tangential_speed[c];
  coulomb_cap_lanes(lanes, [&friction](int c) { return friction[c]; }, time_step);
}

}  // namespace creepdem::laws
