// Rate-process parameters in scenarios and stages: keys resolve to the law, and a stage can
// change temperature and activation energy for itself and the stages after it.
#include <gtest/gtest.h>

#include <filesystem>
#include <sstream>

#include "creepdem/io/scenario.hpp"
#include "creepdem/protocol/run.hpp"
#include "creepdem/protocol/stage.hpp"
#include "helpers.hpp"

namespace creepdem {
namespace {

TEST(RateProcessScenario, KeysReachTheContactModel) {
  const io::Scenario s = io::parse_scenario(
      "[contact]\nfriction_law = \"rate_process_paper\"\ntemperature = 300.0\nflow_unit = 3e-10\n"
      "bonds_per_newton = 2e9\nactivation_energy = 140e3\ninitial_friction_coefficient = 0.9\n",
      "t", ".");
  const laws::ContactModel model = contact_model_from(s.global);
  EXPECT_EQ(model.friction, laws::friction_law_index<laws::RateProcessPaper>);
  const laws::RateProcessPaper law = laws::RateProcessPaper::from(model.friction_values, 1.0);
  EXPECT_EQ(model.friction_values.real("contact.temperature"), 300.0);
  EXPECT_EQ(model.friction_values.real("contact.flow_unit"), 3e-10);
  EXPECT_EQ(model.friction_values.real("contact.bonds_per_newton"), 2e9);
  EXPECT_EQ(model.friction_values.real("contact.activation_energy"), 140e3);
  EXPECT_EQ(law.initial_friction_coefficient, 0.9);
  // B = 2 k T n1 / lambda from these inputs.
  EXPECT_NEAR(law.rate.friction_scale, 2 * constants::boltzmann * 300.0 * 2e9 / 3e-10, 1e-15);
}

TEST(RateProcessScenario, StageChangesActivationEnergyAndTemperature) {
  System s = testing::free_system();
  s.model.friction = laws::friction_law_index<laws::EyringSlider>;
  const auto rate_of = [](const System& system) { return laws::rate_process_of(system.model.friction_values, 1.0); };
  s.particles.add_sphere({0, 0, 0}, 1e-3, testing::density);
  s.time_step = 1e-7;
  s.prepare();
  StageSettings stage;
  stage.max_duration = 1e-6;
  stage.activation_energy = 140e3;
  stage.temperature = 310.0;
  StrainReference reference = StrainReference::of(s.walls.box);
  io::Progress quiet("never");
  const double rate_before = rate_of(s).rate_prefactor;
  run_stage(s, stage, ServoSettings{}, reference, Recorder{}, quiet);
  EXPECT_EQ(s.model.friction_values.real("contact.activation_energy"), 140e3);
  EXPECT_EQ(s.model.friction_values.real("contact.temperature"), 310.0);
  // A = lambda 2kT/h exp(-dF/RT): the ratio of two states is closed-form.
  const double R = constants::gas_constant;
  const double expected = (310.0 / 293.0) * std::exp(-140e3 / (R * 310.0) + 105e3 / (R * 293.0));
  EXPECT_NEAR(rate_of(s).rate_prefactor / rate_before, expected, 1e-12 * expected);
  // A later stage without the keys keeps them.
  StageSettings plain;
  plain.max_duration = 1e-6;
  run_stage(s, plain, ServoSettings{}, reference, Recorder{}, quiet);
  EXPECT_EQ(s.model.friction_values.real("contact.activation_energy"), 140e3);
}

// An accelerated stage ended by a physics error leaves the contacts at eq. (1)'s pace, as a
// finished or stopped one does: a caller that goes on (the Python module) steps unaccelerated.
TEST(RateProcessScenario, AStageEndedByAnErrorLeavesTheContactsUnaccelerated) {
  System s = testing::free_system();
  s.model.friction = laws::friction_law_index<laws::EyringSlider>;
  s.particles.add_sphere({0, 0, 0}, 1e-3, testing::density);
  s.time_step = 1e-7;
  s.prepare();
  s.particles.velocity[0] = {std::nan(""), 0.0, 0.0};
  StageSettings stage;
  stage.max_duration = 1e-5;
  stage.rate_time_scale = 10.0;
  StrainReference reference = StrainReference::of(s.walls.box);
  io::Progress quiet("never");
  EXPECT_THROW(run_stage(s, stage, ServoSettings{}, reference, Recorder{}, quiet), PhysicsError);
  EXPECT_EQ(s.rate_time_scale, 1.0);
}

// A small paper-mode sample compressed and sheared briefly (its contacts have slid), then one
// step with mu0 = 0 (the paper's "infinite time for creep under p0"), with or without the
// stage's reset of the friction state.
double mobilised_friction_after_one_step(bool reset) {
  const std::string text =
      "[sample]\nlength_x = 0.008\nlength_y = 0.008\nlength_z = 0.016\nseed = 3\ngrowth_steps = 3000\n"
      "settle_steps = 1000\n[contact]\nfriction_law = \"rate_process_paper\"\ninitial_friction_coefficient = 0.0\n"
      "[integration]\ntime_step = 4e-7\n[output]\nprogress = \"never\"\nfinal_state = false\nfinal_contacts = false\n"
      "[[stage]]\nname = \"isotropic\"\nstop_at_target_stress = true\nmax_duration = 0.1\n"
      "[[stage]]\nname = \"triaxial\"\naxial_control = \"velocity\"\naxial_velocity = 0.004\nmax_duration = 0.001\n"
      "[[stage]]\nname = \"one_step\"\naxial_control = \"fixed\"\nmax_duration = 4e-7\nreset_friction_state = " +
      std::string(reset ? "true" : "false") + "\n";
  const io::Scenario scenario = io::parse_scenario(text, "reset test", ".");
  const auto out = std::filesystem::temp_directory_path() / ("creepdem_reset_" + std::to_string(reset));
  std::ostringstream log;
  const RunResult run = run_scenario(scenario, out, log);
  std::filesystem::remove_all(out);
  EXPECT_EQ(run.stages.at(2).outcome.steps, 1);
  EXPECT_GT(run.stages.at(2).outcome.last.sphere_contacts, 100);
  return run.stages.at(2).outcome.last.mean_mobilised_friction;
}

TEST(RateProcessScenario, StageResetsTheFrictionStateToTheInitialCoefficient) {
  // Reset: every contact counts as not yet slid, so its first step caps |Fs| at mu0 Fn = 0:
  // no friction is left anywhere, exactly.
  EXPECT_EQ(mobilised_friction_after_one_step(true), 0.0);
  // Without it, the contacts that slid in the triaxial stage keep mu = B asinh(sdot/A).
  EXPECT_GT(mobilised_friction_after_one_step(false), 0.05);
}

}  // namespace
}  // namespace creepdem
