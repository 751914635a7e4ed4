// Rate-and-state friction on one contact driven through a spring (a spring-slider): steady
// sliding, a velocity step and slide-hold-slide against the closed forms of Dieterich-Ruina
// friction with the ageing law.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "creepdem/laws/rate_and_state.hpp"

namespace creepdem::laws {
namespace {

// Fn = 1 N and ks = 1e6 N/m (Table 1): mu is the shear force in newtons, and the spring
// (ks / Fn = 1e6 /m) is a hundred times stiffer than the friction's own a / Dc = 1e4 /m, so a
// change of the load point's speed reaches the contact within a small fraction of Dc.
constexpr double normal_force = 1.0, stiffness = 1e6;
const RateAndState law{0.5, 0.010, 0.008, 1e-6, 1e-6};
const RateAndStateSlip slip_law{0.5, 0.010, 0.008, 1e-6, 1e-6};

// A contact and the load point's speed: each step the spring is loaded by V dt, then slips.
template <typename Law = RateAndState>
struct SpringSlider {
  const Law& law;
  ContactState state;

  explicit SpringSlider(const Law& law_) : law(law_) {}
  // Steady sliding at `speed`, as the law has it.
  static SpringSlider steady_at(const Law& of, double speed) {
    SpringSlider s(of);
    s.state.friction_memory = of.critical_slip / speed;
    s.state.shear_force = {of.steady_friction(speed) * normal_force, 0.0, 0.0};
    return s;
  }
  double friction() const { return norm(state.shear_force) / normal_force; }
  // `steps` steps at load-point speed `speed`; returns the highest mu on the way.
  double drive(double speed, double time_step, long steps) {
    double highest = 0.0;
    for (long k = 0; k < steps; ++k) {
      state.shear_force.x += stiffness * speed * time_step;
      apply_friction(law, state, {normal_force, stiffness, time_step});
      highest = std::max(highest, friction());
    }
    return highest;
  }
};

TEST(RateAndState, SteadySlidingGivesTheClosedForm) {
  // From rest at the new contact's state (theta = Dc/v0, mu0), driven at 10 v0 over 100 Dc:
  // the transients decay as exp(-slip/Dc), gone; what remains is the Newton solve's stop (5e-15
  // in asinh's argument, a x that in mu) and the regularisation's exp(-2 psi / a) ~ 1e-40.
  SpringSlider s(law);
  const double speed = 1e-5, time_step = 1e-4;  // a step slips 1e-3 Dc
  s.drive(speed, time_step, 100000);
  const double closed_form = law.reference_friction +
                             (law.direct_effect - law.evolution_effect) * std::log(speed / law.reference_speed);
  EXPECT_NEAR(s.friction(), closed_form, 1e-12);
  EXPECT_NEAR(s.state.sliding_speed, speed, 1e-12 * speed);
  EXPECT_NEAR(s.state.friction_memory, law.critical_slip / speed, 1e-9 * law.critical_slip / speed);
}

TEST(RateAndState, VelocityStepGivesTheDirectEffectThenRelaxesOverTheCriticalSlip) {
  const double v1 = 1e-6, v2 = 1e-5, time_step = 1e-6;
  SpringSlider s = SpringSlider<>::steady_at(law, v1);
  const double before = s.friction();
  EXPECT_NEAR(s.drive(v1, 1e-4, 1000), before, 1e-12);  // steady stays steady
  // The peak: the direct effect a ln(v2/v1), less what the state evolves while the spring
  // brings the contact up to v2 (a slip of some 1e-8 m, 1 % of Dc: within 2 %).
  const double slip_at_step = s.state.accumulated_slip;
  const double peak = s.drive(v2, time_step, 20000);
  EXPECT_NEAR(peak - before, law.direct_effect * std::log(v2 / v1), 0.02 * law.direct_effect * std::log(v2 / v1));
  // Then theta relaxes towards Dc/v2 as exp(-slip/Dc): at 2 Dc past the step (0.2 Dc of it
  // spent while the contact sped up, whence the 2 %), the rest of its change is e^-2 of it.
  const double theta1 = law.critical_slip / v1, theta2 = law.critical_slip / v2;
  while (s.state.accumulated_slip - slip_at_step < 2.0 * law.critical_slip) s.drive(v2, time_step, 1);
  const double remaining = (s.state.friction_memory - theta2) / (theta1 - theta2);
  EXPECT_NEAR(remaining, std::exp(-2.0), 0.02 * std::exp(-2.0));
  // And the new steady state is (a - b) ln(v2/v1) above the old, to round-off.
  s.drive(v2, 1e-4, 40000);
  EXPECT_NEAR(s.friction() - before, (law.direct_effect - law.evolution_effect) * std::log(v2 / v1), 1e-12);
}

// The peak over steady sliding when sliding at `speed` starts again after a hold of `hold` s.
double peak_after_hold(double speed, double hold) {
  SpringSlider s = SpringSlider<>::steady_at(law, speed);
  const double steady = s.friction();
  s.drive(0.0, 1e-2, static_cast<long>(std::llround(hold / 1e-2)));  // at rest: it ages
  return s.drive(speed, 1e-5, 40000) - steady;
}

TEST(RateAndState, PeakAfterAHoldGrowsAsBTimesTheLogOfTheHold) {
  // Slide-hold-slide: at rest theta ages as theta_ss + t, so on sliding again the peak rises
  // by b ln((theta_ss + t2) / (theta_ss + t1)) from a hold of t1 to one of t2. Within 2 %:
  // the spring's creep in the hold and the state's evolution on reloading differ a little
  // between the two holds.
  const double speed = 1e-5, theta_ss = law.critical_slip / speed;
  const double t1 = 10.0, t2 = 100.0;
  const double rise = peak_after_hold(speed, t2) - peak_after_hold(speed, t1);
  const double expected = law.evolution_effect * std::log((theta_ss + t2) / (theta_ss + t1));
  EXPECT_NEAR(rise, expected, 0.02 * expected);
  EXPECT_GT(peak_after_hold(speed, t1), 0.0);  // a hold strengthens the contact
}

// The slip law: the same steady state, and after a velocity step ln(theta / theta_ss), not
// theta, relaxes as exp(-slip / Dc) (its rate is exact for a constant v over a step).
TEST(RateAndState, SlipLawHasTheSameSteadyStateAndRelaxesInLogTheta) {
  SpringSlider<RateAndStateSlip> s(slip_law);
  s.drive(1e-5, 1e-4, 100000);
  EXPECT_NEAR(s.friction(), law.steady_friction(1e-5), 1e-12);
  const double v1 = 1e-6, v2 = 1e-5, time_step = 1e-6;
  SpringSlider<RateAndStateSlip> t = SpringSlider<RateAndStateSlip>::steady_at(slip_law, v1);
  const double before = t.friction(), slip_at_step = t.state.accumulated_slip;
  // Just after the step the slip law moves ln theta by ln(10) per Dc, 2.6 times the ageing
  // law's 0.9, so while the contact speeds up the state loses 2.6 times the ageing law's 1.4 %
  // of the direct effect: within 4 %.
  const double peak = t.drive(v2, time_step, 20000);
  EXPECT_NEAR(peak - before, slip_law.direct_effect * std::log(v2 / v1),
              0.04 * slip_law.direct_effect * std::log(v2 / v1));
  while (t.state.accumulated_slip - slip_at_step < 2.0 * slip_law.critical_slip) t.drive(v2, time_step, 1);
  const double theta1 = slip_law.critical_slip / v1, theta2 = slip_law.critical_slip / v2;
  const double remaining = std::log(t.state.friction_memory / theta2) / std::log(theta1 / theta2);
  EXPECT_NEAR(remaining, std::exp(-2.0), 0.02 * std::exp(-2.0));
}

TEST(RateAndState, ANewContactStartsAtTheReferenceFriction) {
  ContactState fresh;
  fresh.shear_force = {0.1, 0.0, 0.0};  // far below mu0 Fn: it barely slips
  apply_friction(law, fresh, {normal_force, stiffness, 1e-4});
  // theta from Dc/v0, aged by one step: the state of steady sliding at v0, then at rest.
  EXPECT_NEAR(fresh.friction_memory, (law.initial_state() + 1e-4) / (1.0 + fresh.sliding_speed * 1e-4 / law.critical_slip),
              1e-15);
  EXPECT_NEAR(law.steady_friction(law.reference_speed), law.reference_friction, 1e-12);
}

}  // namespace
}  // namespace creepdem::laws
