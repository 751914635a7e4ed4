// A run whose physics goes wrong stops with the reason: each fault the stop checks look for
// (protocol/health.hpp) is found in a state built to have it and in no sound state, a stage
// stops on it, and a scenario that cannot run sensibly is refused before the first step.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <unistd.h>

#include "creepdem/io/scenario.hpp"
#include "creepdem/protocol/health.hpp"
#include "creepdem/protocol/run.hpp"
#include "creepdem/protocol/stage.hpp"
#include "helpers.hpp"

using namespace creepdem;

namespace {

// 30 spheres of 0.75-1 mm at rest in a 12 mm box with walls, forces evaluated.
System boxed_gas() {
  System s = creepdem::testing::free_system();
  creepdem::testing::fill_random_gas(s, 30, 0.012, 0.0, 0.0, 11);
  s.walls.enabled = true;
  s.walls.box = {{0.0, 0.0, 0.0}, {0.012, 0.012, 0.012}};
  s.time_step = 1e-7;
  s.prepare();
  return s;
}

std::string fault_of(const System& s) {
  const StrainReference reference = StrainReference::of(s.walls.box);
  return physics_fault(s, measure_walls(s, reference)).value_or("");
}

}  // namespace

TEST(Health, SoundStateHasNoFault) { EXPECT_EQ(fault_of(boxed_gas()), ""); }

TEST(Health, NonFiniteVelocityIsAFault) {
  System s = boxed_gas();
  s.particles.velocity[4].x = std::numeric_limits<double>::infinity();
  EXPECT_NE(fault_of(s).find("not finite"), std::string::npos) << fault_of(s);
}

TEST(Health, SphereCrossingATenthOfItsRadiusInAStepIsUnstable) {
  System s = boxed_gas();
  // The smallest radius is 1 mm at most: 0.1 of it in 1e-7 s is 1000 m/s or less.
  s.particles.velocity[3] = {2000.0, 0.0, 0.0};
  const std::string fault = fault_of(s);
  EXPECT_NE(fault.find("integration is unstable: sphere 3 moves"), std::string::npos) << fault;
  EXPECT_NE(fault.find("integration.time_step_safety"), std::string::npos) << fault;
  // A spin does the same: the surface moves omega r, 3e6 x 0.75 mm = 2250 m/s at least.
  System spun = boxed_gas();
  spun.particles.angular_velocity[5] = {0.0, 3e6, 0.0};
  EXPECT_NE(fault_of(spun).find("sphere 5 moves"), std::string::npos) << fault_of(spun);
}

TEST(Health, SphereBeyondAWallByMoreThanItsRadiusHasLeftTheBox) {
  System s = boxed_gas();
  const double r = s.particles.radius[2];
  s.particles.position[2].z = s.walls.box.upper.z + 0.99 * r;  // still touching the wall: sound
  EXPECT_EQ(fault_of(s), "");
  s.particles.position[2].z = s.walls.box.upper.z + 1.01 * r;
  EXPECT_NE(fault_of(s).find("sphere 2 at"), std::string::npos) << fault_of(s);
  EXPECT_NE(fault_of(s).find("has left the box"), std::string::npos) << fault_of(s);
}

TEST(Health, CrossedWallsAndAFullBoxAreFaults) {
  System s = boxed_gas();
  s.walls.box.upper.y = s.walls.box.lower.y - 1e-3;
  EXPECT_NE(fault_of(s).find("the walls crossed: the box is -0.001 m long along y"), std::string::npos) << fault_of(s);
  // 30 spheres of at least 0.75 mm hold 5.3e-8 m^3 or more: a 3.5 mm cube (4.3e-8 m^3) is full.
  System full = boxed_gas();
  full.walls.box.upper = {0.0035, 0.0035, 0.0035};
  EXPECT_NE(fault_of(full).find("the porosity is -"), std::string::npos) << fault_of(full);
}

TEST(Health, NeighbourListAboveWhatSizesAllowIsAFault) {
  // Every sphere at the box's centre: all pairs are listed. The bound for radii 0.75-1 mm and
  // a 0.1 mm skin is ((2 x 1 + 0.1 + 0.75) / 0.75)^3 = 54.9 pairs a sphere at most; 150
  // spheres in one place give 74.5.
  System s = creepdem::testing::free_system();
  creepdem::testing::fill_random_gas(s, 150, 0.03, 0.0, 0.0, 5);
  s.walls.enabled = true;
  s.walls.box = {{0.0, 0.0, 0.0}, {0.03, 0.03, 0.03}};
  s.time_step = 1e-7;
  for (Vec3& x : s.particles.position) x = {0.015, 0.015, 0.015};
  s.prepare();
  for (Vec3& v : s.particles.velocity) v = {};
  EXPECT_EQ(s.neighbours.pair_count(), 150u * 149u / 2u);
  EXPECT_NE(fault_of(s).find("the neighbour list holds 11175 pairs"), std::string::npos) << fault_of(s);
}

// The message of the PhysicsError a 1000-step stage named "gas" stops with ("" if none).
std::string stage_stop(System& s) {
  StageSettings stage;
  stage.name = "gas";
  stage.max_duration = 1e-4;
  StrainReference reference = StrainReference::of(s.walls.box);
  io::Progress quiet("never");
  try {
    run_stage(s, stage, ServoSettings{}, reference, Recorder{}, quiet);
  } catch (const PhysicsError& e) {
    return e.what();
  }
  return "";
}

TEST(Health, StageStopsAtTheCheckThatSeesAFault) {
  System fast = boxed_gas();
  fast.particles.velocity[3] = {2000.0, 0.0, 0.0};
  const std::string unstable = stage_stop(fast);
  EXPECT_NE(unstable.find("stage 'gas', step 100 of the stage (t = 1e-05 s)"), std::string::npos) << unstable;
  EXPECT_NE(unstable.find("integration is unstable"), std::string::npos) << unstable;
  // A NaN velocity makes the position NaN after the next step; the check at step 100 sees it.
  System broken = boxed_gas();
  broken.particles.velocity[7].y = std::nan("");
  const std::string not_finite = stage_stop(broken);
  EXPECT_NE(not_finite.find("step 100 of the stage"), std::string::npos) << not_finite;
  EXPECT_NE(not_finite.find("not finite"), std::string::npos) << not_finite;
  System sound = boxed_gas();
  EXPECT_EQ(stage_stop(sound), "");
}

TEST(Health, ScenariosThatCannotRunAreRefusedBeforeTheFirstStep) {
  const auto refusal = [](const std::string& text) -> std::string {
    try {
      std::ostringstream log;
      make_system(io::parse_scenario(text, "test", "."), log);
    } catch (const io::ScenarioError& e) {
      return e.what();
    }
    return "";
  };
  const std::string packing = std::string("[sample]\nsource = \"file\"\nfile = \"") + CREEPDEM_SOURCE_DIR +
                              "/examples/small_packing.csv\"\n";
  // sqrt(m_min/k_max) of the small packing is 2.167e-6 s.
  EXPECT_NE(refusal(packing + "[integration]\ntime_step = 2.2e-5\n").find("integration.time_step = 2.2e-05 s is 10.2 x"),
            std::string::npos);
  EXPECT_EQ(refusal(packing + "[integration]\ntime_step = 4e-7\n"), "");
  EXPECT_NE(refusal("[sample]\nlength_x = 0.001\nlength_y = 0.001\nlength_z = 0.001\n").find("the sample has no spheres"),
            std::string::npos);
}

// Through the command line: platens driven at 10 m/s crush the small packing within a
// millisecond; the run stops with exit code 3, the stage marked failed in stages.csv, the rows
// so far kept, and in a sweep the run's row says failed.
TEST(Health, CrushedSampleEndsTheRunWithExitCodeThreeAndAFailedStage) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "creepdem_health_crush";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "crush.toml") << "[sample]\nsource = \"file\"\nfile = \"" << CREEPDEM_SOURCE_DIR
                                    << "/examples/small_packing.csv\"\n[output]\nprogress = \"never\"\n"
                                       "[[stage]]\nname = \"crush\"\naxial_control = \"velocity\"\n"
                                       "axial_velocity = 10.0\nmax_duration = 0.001\n";
  const std::string cli = std::string(CREEPDEM_CLI) + " run " + (dir / "crush.toml").string() + " --out " +
                          (dir / "out").string() + " > " + (dir / "terminal.txt").string() + " 2>&1";
  const int status = std::system(cli.c_str());
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 3);
  std::ifstream stages(dir / "out" / "stages.csv");
  std::string header, row;
  std::getline(stages, header);
  std::getline(stages, row);
  EXPECT_EQ(row.substr(0, row.find(",,")), "0,crush,failed,0") << row;
  EXPECT_TRUE(std::filesystem::exists(dir / "out" / "timeseries.csv.part"));
  EXPECT_FALSE(std::filesystem::exists(dir / "out" / "timeseries.csv"));

  std::ofstream(dir / "crush_sweep.toml") << "scenario = \"crush.toml\"\n[values]\n\"stage.crush.axial_velocity\" = [10.0]\n";
  const std::string sweep = std::string(CREEPDEM_CLI) + " sweep " + (dir / "crush_sweep.toml").string() + " --out " +
                            (dir / "sweep").string() + " > /dev/null 2>&1";
  const int sweep_status = std::system(sweep.c_str());
  ASSERT_TRUE(WIFEXITED(sweep_status));
  EXPECT_EQ(WEXITSTATUS(sweep_status), 1);
  std::ifstream table(dir / "sweep" / "sweep.csv");
  std::getline(table, header);
  std::getline(table, row);
  EXPECT_EQ(row.substr(0, row.find(",,")), "0,run_000,10,failed") << row;
  std::filesystem::remove_all(dir);
}

TEST(Health, RunsThatCannotBeginAreRefusedNamingTheKeys) {
  const auto run_refusal = [](const std::string& text) -> std::string {
    const auto out = std::filesystem::temp_directory_path() / "creepdem_health_refusal";
    try {
      std::ostringstream log;
      run_scenario(io::parse_scenario(text, "test", "."), out, log);
    } catch (const io::ScenarioError& e) {
      std::filesystem::remove_all(out);
      return e.what();
    }
    std::filesystem::remove_all(out);
    return "";
  };
  const std::string packing = std::string("[sample]\nsource = \"file\"\nfile = \"") + CREEPDEM_SOURCE_DIR +
                              "/examples/small_packing.csv\"\n[output]\nprogress = \"never\"\n";
  EXPECT_NE(run_refusal(packing).find("the scenario has no [[stage]]"), std::string::npos);
  // exp(-105e3 / (8.314 x 1)) underflows to 0: A = 0 and asinh(v/A) would be infinite.
  const std::string cold = run_refusal(packing + "[contact]\nfriction_law = \"rate_process\"\ntemperature = 1.0\n"
                                                 "[[stage]]\nname = \"s\"\nmax_duration = 1e-6\n");
  EXPECT_NE(cold.find("contact: T = 1 K and dF = 105000 J/mol give A = 0 m/s"), std::string::npos) << cold;
  const std::string cold_stage = run_refusal(packing + "[contact]\nfriction_law = \"rate_process\"\n"
                                                       "[[stage]]\nname = \"s\"\nmax_duration = 1e-6\ntemperature = 1.0\n");
  EXPECT_NE(cold_stage.find("stage 1: T = 1 K"), std::string::npos) << cold_stage;
  // A 10 m box of 1.5-2 mm spheres: 2.1e11 spheres, beyond 32-bit indices and any memory.
  const std::string big = run_refusal("[sample]\nlength_x = 10.0\nlength_y = 10.0\nlength_z = 10.0\n"
                                      "[[stage]]\nname = \"s\"\nmax_duration = 1e-6\n");
  EXPECT_NE(big.find("the sample would hold 2.1e+11 spheres"), std::string::npos) << big;
  // 1e6 s at 1e-12 s a step: 1e18 steps.
  const std::string endless = run_refusal(packing + "[integration]\ntime_step = 1e-12\n"
                                                    "[[stage]]\nname = \"s\"\nmax_duration = 1e6\n");
  EXPECT_NE(endless.find("is 1e+18 time steps"), std::string::npos) << endless;
  // A stress target with no stress-controlled wall is refused as the scenario is read.
  try {
    io::parse_scenario(packing + "[[stage]]\nname = \"s\"\naxial_control = \"fixed\"\nlateral_control = \"fixed\"\n"
                                 "stop_at_target_stress = true\n",
                       "test", ".");
    FAIL() << "accepted";
  } catch (const io::ScenarioError& e) {
    EXPECT_NE(std::string(e.what()).find("'stage.stop_at_target_stress' = true needs a stress-controlled wall"),
              std::string::npos)
        << e.what();
  }
}

TEST(Health, NegativeStrainLimitIsReachedByExtension) {
  // Platens drawn apart at 2 mm/s each on the 16.4 mm small packing: 0.245 /s, so -0.1 %
  // takes 4.1 ms, about 9,400 steps of 4.33e-7 s, and a 100-step check overshoots by at most
  // 1.1e-5. The stage ends there, not at its first check (a one-way comparison would).
  const io::Scenario scenario = io::parse_scenario(
      std::string("[sample]\nsource = \"file\"\nfile = \"") + CREEPDEM_SOURCE_DIR +
          "/examples/small_packing.csv\"\n[output]\nprogress = \"never\"\nfinal_state = false\nfinal_contacts = false\n"
          "[[stage]]\nname = \"extension\"\naxial_control = \"velocity\"\naxial_velocity = -0.002\n"
          "lateral_control = \"fixed\"\nstop_axial_strain = -0.001\nmax_duration = 0.01\n",
      "test", ".");
  const auto out = std::filesystem::temp_directory_path() / "creepdem_health_extension";
  std::ostringstream log;
  const RunResult run = run_scenario(scenario, out, log);
  std::filesystem::remove_all(out);
  const StageOutcome& outcome = run.stages.at(0).outcome;
  EXPECT_EQ(outcome.end, StageEnd::strain_reached);
  EXPECT_LE(outcome.last.axial_strain, -0.001);
  EXPECT_GT(outcome.last.axial_strain, -0.001011);
  EXPECT_GT(outcome.steps, 9000);
}

TEST(Health, NaNStressIsNeverATargetReached) {
  Measurement m;
  m.wall_stress = {std::nan(""), 1e5, 1e5};
  m.unbalanced_force_ratio = 0.0;
  StageSettings stage;
  stage.controls[0] = {WallControl::stress, 1e5, 0.0, 0.0};
  EXPECT_FALSE(stress_target_reached(m, stage));
  m.wall_stress.x = 1e5;
  EXPECT_TRUE(stress_target_reached(m, stage));
}

// The small packing run through `stages` ([[stage]] tables), into a folder removed after: what
// the run returned, and its log.
std::pair<RunResult, std::string> run_small_packing(const std::string& stages) {
  const io::Scenario scenario = io::parse_scenario(
      std::string("[sample]\nsource = \"file\"\nfile = \"") + CREEPDEM_SOURCE_DIR +
          "/examples/small_packing.csv\"\n[output]\nprogress = \"never\"\nfinal_state = false\nfinal_contacts = false\n" +
          stages,
      "test", ".");
  const auto out = std::filesystem::temp_directory_path() / ("creepdem_health_log_" + std::to_string(getpid()));
  std::ostringstream log;
  const RunResult run = run_scenario(scenario, out, log);
  std::filesystem::remove_all(out);
  return {run, log.str()};
}

TEST(Health, StageWhoseLimitHeldAtItsStartSaysSo) {
  // A squeeze to 0.1 % axial strain, then a stage to 0.05 %: it ends at its first check.
  const auto [run, log] = run_small_packing(
      "[[stage]]\nname = \"squeeze\"\naxial_control = \"velocity\"\naxial_velocity = 0.002\n"
      "stop_axial_strain = 0.001\nmax_duration = 0.01\n"
      "[[stage]]\nname = \"again\"\naxial_control = \"velocity\"\naxial_velocity = 0.002\n"
      "stop_axial_strain = 0.0005\nmax_duration = 0.01\n");
  EXPECT_EQ(run.stages.at(1).outcome.steps, 100);
  EXPECT_NE(log.find("warning: stage 1 'again' ended at once: stage.stop_axial_strain = 0.0005 was already passed"),
            std::string::npos)
      << log;
  EXPECT_EQ(log.find("stage 0 'squeeze' ended at once"), std::string::npos);
}

TEST(Health, StageThatNeverReachedItsDeviatorLimitSaysSo) {
  // A loading stage asked for a q the small packing cannot carry in 5 ms: it runs out of time,
  // and a creep stage after it would hold whatever q it reached.
  const auto [run, log] = run_small_packing(
      "[[stage]]\nname = \"load\"\naxial_control = \"velocity\"\naxial_velocity = 0.002\n"
      "stop_deviator_stress = 1e9\nmax_duration = 0.005\n"
      "[[stage]]\nname = \"short\"\naxial_control = \"velocity\"\naxial_velocity = 0.002\n"
      "stop_deviator_stress = 1e9\nstop_axial_strain = 0.5\nmax_duration = 0.0001\n");
  ASSERT_EQ(run.stages.size(), 2u);
  EXPECT_EQ(run.stages[0].outcome.end, StageEnd::duration_elapsed);
  EXPECT_NE(log.find("warning: stage 0 'load' ran its whole duration (0.00500014 s) without q reaching its limit 1e+09 Pa"),
            std::string::npos)
      << log;
  EXPECT_NE(log.find("warning: stage 1 'short' ran its whole duration"), std::string::npos) << log;
}
