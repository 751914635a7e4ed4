// Rate-process friction against eq. (1)-(3) of Kwok & Bolton (2010) and the closed forms of
// a single contact: steady creep under constant load, steady friction under constant speed.
#include <gtest/gtest.h>

#include <cmath>

#include "creepdem/laws/rate_process.hpp"

namespace creepdem::laws {
namespace {

const RateProcess paper = RateProcess::from(RateProcessInputs{});  // T 293 K, lambda 2.8e-10 m, n1 1e9 /N, dF 105 kJ/mol
constexpr double normal_force = 3.0, stiffness = 1e6;

TEST(RateProcess, DerivedConstantsReproduceEquationThree) {
  // Eq. (3): sdot = 6.4e-16 sinh(34 mu), from the paper's inputs and its 3-digit k, h, R.
  const RateProcess as_paper = RateProcess::from(RateProcessInputs{}, constants::paper_rounded);
  EXPECT_NEAR(as_paper.rate_prefactor / 6.4e-16, 1.0, 0.02);      // 6.39e-16
  EXPECT_NEAR((1.0 / as_paper.friction_scale) / 34.0, 1.0, 0.02);  // 34.6, printed as 34
  // With CODATA constants 1/B is the same to 4 digits, while A moves by dF/RT * dR/R
  // = 43.1 * 5.4e-4 = 2.3% (R = 8.3145 against the paper's 8.31): a 2.5% bound is that shift.
  EXPECT_NEAR((1.0 / paper.friction_scale) / 34.0, 1.0, 0.02);
  EXPECT_NEAR(paper.rate_prefactor / 6.4e-16, 1.0, 0.025);
  // The rate law with eq. (3)'s own constants is eq. (3) at every mu (round-off only). With
  // the unrounded 1/B = 34.6 the rate at mu = 1 is e^0.6 = 1.8 times eq. (3): the paper's
  // rounding of B, amplified by the exponent, not a difference in the law.
  const RateProcess eq3_constants{6.4e-16, 1.0 / 34.0};
  for (double mu : {0.2, 0.5, 0.8, 1.0}) {
    const double eq3 = 6.4e-16 * std::sinh(34.0 * mu);
    EXPECT_NEAR(sliding_speed(eq3_constants, mu) / eq3, 1.0, 1e-12) << mu;
    EXPECT_NEAR(std::exp(log_sliding_speed(eq3_constants, mu)) / eq3, 1.0, 1e-12) << mu;
  }
}

TEST(RateProcess, FrictionFromSpeedInvertsTheRateLaw) {
  for (double mu : {1e-6, 0.01, 0.2, 0.5, 0.8, 1.0, 1.5}) {
    EXPECT_NEAR(mobilised_friction(paper, sliding_speed(paper, mu)), mu, 1e-12 * std::max(mu, 1.0)) << mu;
  }
  // Eq. (2) is the large-speed form: mu = B (ln(sdot/v0) + dF/RT), v0 = lambda kT/h.
  const RateProcessInputs in;
  const double v0 = in.flow_unit * constants::boltzmann * in.temperature / constants::planck;
  for (double v : {1e-9, 1e-6, 1e-2}) {
    const double eq2 = paper.friction_scale *
                       (std::log(v / v0) + in.activation_energy / (constants::gas_constant * in.temperature));
    EXPECT_NEAR(mobilised_friction(paper, v), eq2, 1e-12);
  }
}

TEST(RateProcess, LogFormStaysFiniteWhereSinhOverflows) {
  const double mu = 1000.0 * paper.friction_scale;  // sinh(1000) overflows a double
  EXPECT_TRUE(std::isinf(std::sinh(1000.0)));
  EXPECT_NEAR(log_sliding_speed(paper, mu), std::log(paper.rate_prefactor) + 1000.0 - std::log(2.0), 1e-9);
  EXPECT_NEAR(log_sliding_speed(paper, 0.5), std::log(sliding_speed(paper, 0.5)), 1e-12);
}

// The slider's slip in one step when the spring starts at `force`, with no new displacement.
double creep_rate_under_load(const RateProcess& rate, double mu, double dt) {
  ContactState state;
  state.shear_force = {0, mu * normal_force, 0};
  apply_friction(EyringSlider{rate}, state, {normal_force, stiffness, dt});
  return state.sliding_speed;
}

TEST(EyringSlider, SteadyCreepUnderConstantLoadFollowsEquationOne) {
  // Over a step short enough that the spring unloads by less than 1e-5 of B Fn, the slider
  // slips at the rate of the load it starts with: sdot = A sinh(mu/B).
  for (double mu : {0.2, 0.5, 0.8, 1.0}) {
    const double expected = sliding_speed(paper, mu);
    const double dt = 1e-5 * paper.friction_scale * normal_force / (stiffness * expected);
    EXPECT_NEAR(creep_rate_under_load(paper, mu, dt) / expected, 1.0, 0.01) << mu;
  }
}

// Drives one contact at constant tangential speed: the spring loads until the slider slips
// at the driving speed, where |Fs| / Fn = mu(v). Returns the final mobilised friction.
double steady_friction_at_speed(double v, double dt, double duration) {
  ContactState state;
  const EyringSlider law{paper};
  const auto steps = static_cast<long>(std::ceil(duration / dt));
  for (long k = 0; k < steps; ++k) {
    state.shear_force -= stiffness * Vec3{0, v * dt, 0};
    apply_friction(law, state, {normal_force, stiffness, dt});
    if (!std::isfinite(state.shear_force.y)) return NAN;
  }
  return norm(state.shear_force) / normal_force;
}

TEST(EyringSlider, ConstantSpeedConvergesToEquationTwo) {
  for (double v : {1e-9, 1e-7, 1e-5, 1e-3, 1e-2}) {
    const double mu = mobilised_friction(paper, v);
    // Spring loading time mu Fn/(ks v) and slider relaxation time B Fn/(ks v) set the scales.
    const double loading = mu * normal_force / (stiffness * v);
    const double relaxation = paper.friction_scale * normal_force / (stiffness * v);
    const double mobilised = steady_friction_at_speed(v, 0.1 * relaxation, 2.0 * loading + 30.0 * relaxation);
    EXPECT_NEAR(mobilised / mu, 1.0, 0.01) << "v = " << v;
  }
}

TEST(EyringSlider, OneStepSolutionAgreesWithNewtonToRoundOff) {
  // Where the one-step solution (slow_creep_step) holds, it must land where Newton's method
  // does: within Newton's stop (5e-15 in u) plus its own bound (7e-16), so force_scale to
  // 6e-15 / u0 and the slip rate to 6e-15 coth(u) relative; u0 >= 10 here, so 1e-15 and 1e-14
  // bound both. Mobilised friction 0.3 to 1.2 spans slow creep to Newton's fast sliding.
  const double ks = 1e6, dt = 4.33e-7, spring = ks * paper.rate_prefactor * dt;
  int solved = 0, beyond_one_newton_step = 0, left_to_newton = 0;
  for (double fn : {0.01, 1.0, 10.0})
    for (double mu = 0.3; mu <= 1.2; mu += 0.005) {
      const double trial = mu * fn;
      const SlowCreepStep quick = slow_creep_step(trial, fn, spring, paper);
      const SliderSolution newton = newton_slider_slip(trial, fn, ks, dt, paper);
      if (!quick.solved) {
        ++left_to_newton;
        continue;
      }
      ++solved;
      beyond_one_newton_step += newton.iterations >= 2;
      EXPECT_NEAR(quick.force_scale, newton.force_scale, 1e-15) << fn << " " << mu;
      EXPECT_NEAR(quick.slip_rate / newton.slip_rate, 1.0, 1e-14) << fn << " " << mu;
    }
  // Both regimes are met: contacts Newton needs two steps for, and contacts left to it.
  EXPECT_GT(beyond_one_newton_step, 5);
  EXPECT_GT(left_to_newton, 5);
  EXPECT_GT(solved, 100);
}

TEST(EyringSlider, StableAtHugeStepsAndFastSliding) {
  // 1 m/s, dt = 100 x sqrt(m/k) of a Table 1 sphere (2.2e-4 s): a step slips ~2e-4 m, far more
  // than the spring's reach (mu Fn / ks ~ 3e-6 m). The implicit slip must stay bounded.
  const double v = 1.0, critical = 2.16e-6;
  const double mu = mobilised_friction(paper, v);
  double previous_error = INFINITY;
  for (double dt : {100 * critical, 10 * critical, critical, 0.1 * critical, 0.01 * critical}) {
    const double mobilised = steady_friction_at_speed(v, dt, 400 * critical);
    ASSERT_TRUE(std::isfinite(mobilised)) << dt;
    EXPECT_LE(mobilised, mu * (1 + 1e-9)) << dt;  // never above the steady value: no growth
    const double error = std::abs(mobilised - mu);
    EXPECT_LE(error, previous_error + 1e-12) << "error grows as dt falls at dt = " << dt;
    previous_error = error;
  }
  EXPECT_LT(previous_error / mu, 1e-3);
}

TEST(EyringSlider, NoOverflowOverTheWholeRange) {
  for (double v = 1e-20; v <= 10.0; v *= 10.0)
    for (double dt = 1e-9; dt <= 1e3; dt *= 100.0) {
      ContactState state;
      for (int k = 0; k < 20; ++k) {
        state.shear_force -= stiffness * Vec3{v * dt, 0, 0};
        apply_friction(EyringSlider{paper}, state, {normal_force, stiffness, dt});
      }
      ASSERT_TRUE(std::isfinite(state.shear_force.x) && std::isfinite(state.sliding_speed)) << v << " " << dt;
      // The slider never holds more than its steady force at the driving speed (first-order
      // relaxation from below), and never reverses the load.
      EXPECT_LE(norm(state.shear_force), normal_force * mobilised_friction(paper, v) * (1 + 1e-9) + 1e-300);
      EXPECT_LE(state.shear_force.x, 0.0);
    }
}

TEST(EyringSlider, ActivationEnergyRescalesTheRate) {
  // Raising dF by 5 kJ/mol divides A, hence the creep rate at fixed mu, by exp(5000/(RT)).
  RateProcessInputs higher;
  higher.activation_energy += 5e3;
  const RateProcess slower = RateProcess::from(higher);
  const double factor = std::exp(5e3 / (constants::gas_constant * higher.temperature));
  for (double mu : {0.3, 0.6}) {
    const double dt = 1e-5 * paper.friction_scale * normal_force / (stiffness * sliding_speed(paper, mu));
    const double ratio = creep_rate_under_load(paper, mu, dt) / creep_rate_under_load(slower, mu, dt);
    EXPECT_NEAR(ratio / factor, 1.0, 0.01) << mu;
  }
}

TEST(PaperMode, StickUntilInitialFrictionThenRateDependentCap) {
  const RateProcessPaper law{paper, 0.9};
  ContactState state;
  const double v = 1e-3, dt = 1e-7;
  bool slid = false;
  for (int k = 1; k <= 60000; ++k) {
    const double before = norm(state.shear_force);
    state.shear_force -= stiffness * Vec3{0, v * dt, 0};
    const bool sliding = apply_friction(law, state, {normal_force, stiffness, dt, v});
    if (!slid) {
      if (sliding) {
        // First slip: the spring had just passed 0.9 Fn.
        EXPECT_GT(before + stiffness * v * dt, 0.9 * normal_force * (1 - 1e-12));
        EXPECT_NEAR(norm(state.shear_force), 0.9 * normal_force, 1e-12);
        slid = true;
      } else {
        EXPECT_EQ(state.accumulated_slip, 0.0);
        EXPECT_LE(norm(state.shear_force), 0.9 * normal_force);
      }
    }
  }
  ASSERT_TRUE(slid);
  // Once sliding at v, the cap is mu(v) = B asinh(v/A) from the previous step's speed.
  EXPECT_NEAR(norm(state.shear_force) / normal_force, mobilised_friction(paper, v), 1e-12);
}

}  // namespace
}  // namespace creepdem::laws

namespace creepdem::laws {
namespace {

TEST(InlineExponential, PairMatchesLibmBothWays) {
  // The slider's sinh and cosh come from e^u and e^-u of one series: each as good as libm's,
  // 2 ulp = 4.4e-16 relative, over |u| <= 700.
  double worst_plus = 0.0, worst_minus = 0.0;
  for (double x = -700.0; x <= 700.0; x += 0.0137) {
    const ExponentialPair e = inline_exp_pair(x);
    worst_plus = std::max(worst_plus, std::abs(e.plus - std::exp(x)) / std::exp(x));
    worst_minus = std::max(worst_minus, std::abs(e.minus - std::exp(-x)) / std::exp(-x));
  }
  EXPECT_LT(worst_plus, 4.5e-16);
  EXPECT_LT(worst_minus, 4.5e-16);
  EXPECT_EQ(inline_exp_pair(0.0).plus, 1.0);
  EXPECT_EQ(inline_exp_pair(0.0).minus, 1.0);
}

TEST(RateProcess, InlineLogarithmIsWithinTwoUlpOfLibm) {
  // Over 600 decades (10^-300 to 10^300) and finely around 1, where ln x is small: the error in
  // units in the last place of std::log's result.
  double worst = 0.0;
  const auto check = [&worst](double x) {
    const double exact = std::log(x);
    const double ulp = std::nextafter(std::abs(exact), INFINITY) - std::abs(exact);
    worst = std::max(worst, std::abs(inline_log(x) - exact) / ulp);
  };
  for (double e = -300.0; e <= 300.0; e += 0.000731) check(std::pow(10.0, e));
  for (double x = 0.5; x < 2.0; x += 1.37e-6)
    if (x != 1.0) check(x);
  EXPECT_LE(worst, 2.0);
  EXPECT_EQ(inline_log(1.0), 0.0);
  EXPECT_EQ(inline_log(2.0), std::log(2.0));
}

// A law's lanes against its one-contact form, == on every field, over contact_lanes contacts
// that `setup(c, state, normal_force, tangential_speed)` describes (this step's tangential
// speed is read by paper mode only).
template <typename Law, typename Setup>
void expect_lanes_match_one_contact_form(const Law& law, Setup setup) {
  constexpr int count = contact_lanes;
  ContactState one[count];
  double speed[count];
  FrictionLanes lanes;
  lanes.count = count;
  const double ks = 1e6, dt = 4.33e-7;
  for (int c = 0; c < count; ++c) {
    setup(c, one[c], lanes.normal_force[c], speed[c]);
    lanes.load(c, one[c]);
    lanes.current_tangential_speed[c] = speed[c];
    lanes.tangential_stiffness[c] = ks;
  }
  apply_friction_lanes(law, lanes, dt);
  for (int c = 0; c < count; ++c) {
    apply_friction(law, one[c], {lanes.normal_force[c], ks, dt, speed[c]});
    EXPECT_EQ(lanes.state(c), one[c]) << c;
  }
}

TEST(EyringSlider, BatchClonesGiveTheScalarBits) {
  // The lanes run as the widest vector clone this CPU has (AVX-512, AVX2 or SSE2); the
  // one-contact path is compiled for the x86-64 baseline only. The same IEEE operations
  // in a different width must give the same bits, or results would depend on the machine.
  expect_lanes_match_one_contact_form(
      EyringSlider{RateProcess::from(RateProcessInputs{})},
      [](int c, ContactState& state, double& normal, double& speed) {
        normal = 0.1 + 0.37 * c;
        const double mu = 0.0175 * c;  // 0 to 1.1: unloaded, slow creep, Newton's fast sliding
        state.shear_force = {0.8 * mu * normal, -0.6 * mu * normal, 1e-3 * mu};
        state.accumulated_slip = 1e-9 * c;
        speed = 0.0;
      });
}

TEST(EyringSlider, AcceleratedLanesGiveNewtonsScalarBits) {
  // Accelerated creep (A times 1e3 to 1e9) leaves most contacts to Newton's method, which the
  // lanes run side by side: the same bits as the one-contact path whether a contact starts at
  // T/(B Fn) or at asinh(T/(ks A dt)), takes one step or many, lies past sinh's range
  // (mu/B > 700) or has no strength.
  const double ks = 1e6, dt = 4.33e-7;
  int from_asinh = 0, several_steps = 0, past_range = 0;
  for (const double scale : {1e3, 1e6, 1e9}) {
    const RateProcess fast{paper.rate_prefactor * scale, paper.friction_scale};
    const auto setup = [&](int c, ContactState& state, double& normal, double& speed) {
      normal = c % 9 == 0 ? 0.0 : 0.05 + 0.41 * c;
      const double mu = c == 7 ? 30.0 : 0.02 * c;  // 0 to 1.3, and one far past sinh's range
      state.shear_force = {0.6 * mu * normal + 1e-6 * (c % 9 == 0), -0.8 * mu * normal, 0.0};
      speed = 0.0;
      const double trial = mu * normal, spring = ks * fast.rate_prefactor * dt, b_fn = fast.friction_scale * normal;
      if (trial > 0.0 && b_fn > 0.0 && !slow_creep_step(trial, normal, spring, fast).solved) {
        const double u0 = trial / b_fn;
        from_asinh += spring * std::sinh(std::min(u0, 700.0)) > trial;
        past_range += u0 > 700.0;
        several_steps += newton_slider_slip(trial, normal, ks, dt, fast).iterations >= 3;
      }
    };
    expect_lanes_match_one_contact_form(EyringSlider{fast}, setup);
  }
  EXPECT_GT(from_asinh, 20);
  EXPECT_GT(several_steps, 20);
  EXPECT_GT(past_range, 0);
}

// Coulomb's and paper mode's lanes: some contacts stick, some slide, some carry no shear
// force, some have slid before (paper mode then takes mu from last step's speed, including 0).
void sticking_and_sliding(int c, ContactState& state, double& normal, double& speed) {
  normal = 0.05 + 0.29 * c;
  const double mobilised = 0.03 * c;  // 0 to 1.9 of Fn
  state.shear_force = {0.6 * mobilised * normal, 0.8 * mobilised * normal, 0.0};
  state.accumulated_slip = c % 3 == 0 ? 0.0 : 1e-9 * c;
  state.friction_memory = c % 5 == 0 ? 0.0 : 1e-7 * c;
  speed = 2e-7 * c;
}

TEST(FrictionLanes, CoulombMatchesItsOneContactForm) {
  expect_lanes_match_one_contact_form(Coulomb{0.5}, sticking_and_sliding);
}

TEST(FrictionLanes, PaperModeMatchesItsOneContactForm) {
  expect_lanes_match_one_contact_form(RateProcessPaper{RateProcess::from(RateProcessInputs{}), 0.5},
                                      sticking_and_sliding);
}

}  // namespace
TEST(EyringSlider, NoNormalForceReleasesTheShearWithoutNaN) {
  // A pair whose overlap rounds to 0 carries no normal force: the slider has no strength and
  // slips its whole elastic shear in the step, |Fs| = 0 (B Fn asinh(...) = 0), slip = |Fs|/ks.
  for (const double dt : {4e-7, 1e-9}) {
    ContactState state;
    state.shear_force = {3e-4, -4e-4, 0.0};  // |Fs| = 5e-4 N from when the pair was loaded
    apply_friction(EyringSlider{paper}, state, {0.0, stiffness, dt});
    EXPECT_EQ(state.shear_force, (Vec3{0.0, 0.0, 0.0}));
    EXPECT_DOUBLE_EQ(state.accumulated_slip, 5e-4 / stiffness);
    EXPECT_DOUBLE_EQ(state.sliding_speed, 5e-4 / (stiffness * dt));
  }
  // The same in the lanes, beside loaded contacts.
  expect_lanes_match_one_contact_form(
      EyringSlider{paper}, [](int c, ContactState& state, double& normal, double& speed) {
        normal = c % 4 == 0 ? 0.0 : 0.2 * c;
        state.shear_force = {1e-3 * c, 0.0, 0.0};
        speed = 0.0;
      });
}

}  // namespace creepdem::laws
