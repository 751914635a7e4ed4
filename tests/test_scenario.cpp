// Scenario validation: every bad input stops the run before any step, with a message naming
// the key, the value and what is allowed, and leaves no output behind.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>

#include "creepdem/io/scenario.hpp"
#include "scenario_errors.hpp"
#include "creepdem/io/sweep_file.hpp"
#include "creepdem/protocol/stage.hpp"

namespace creepdem {
namespace {

namespace fs = std::filesystem;

using test::scenario_error;

TEST(Scenario, DefaultsResolveAndMatchTableOne) {
  const io::Scenario s = io::parse_scenario(io::default_scenario_text(), "default", ".");
  EXPECT_EQ(s.global.real("contact.normal_stiffness"), 1e6);
  EXPECT_EQ(s.global.real("contact.tangential_stiffness"), 1e6);
  EXPECT_EQ(s.global.real("sample.density"), 2650.0);
  EXPECT_EQ(s.global.real("sample.length_z"), 0.04);
  EXPECT_EQ(s.global.real("integration.damping"), 0.7);
  EXPECT_EQ(s.global.integer("output.snapshot_every_steps"), 20000);  // the quick start's ParaView files
  // The paper's workflow: isotropic compression, triaxial compression at 5 %/s, creep.
  ASSERT_EQ(s.stages.size(), 3u);
  EXPECT_EQ(s.stages[0].real("stage.axial_stress"), 1e6);
  EXPECT_EQ(s.stages[1].real("stage.axial_velocity"), 0.001);  // 2 x 1 mm/s over 40 mm = 5 %/s
  EXPECT_EQ(s.stages[1].real("stage.velocity_ramp_time"), 0.08);
  EXPECT_TRUE(s.stages[2].boolean("stage.hold_axial_stress"));
  // Resolved output parses back to the same values.
  const io::Scenario again = io::parse_scenario(io::resolved_scenario_toml(s), "resolved", ".");
  EXPECT_EQ(again.global.values(), s.global.values());
  EXPECT_EQ(again.stages[0].values(), s.stages[0].values());
}

TEST(Scenario, UnknownKeyIsNamedWithTheKnownOnes) {
  const std::string e = scenario_error("[contact]\nnormal_stifness = 1e6\n");
  EXPECT_NE(e.find("contact.normal_stifness"), std::string::npos) << e;
  EXPECT_NE(e.find("normal_stiffness"), std::string::npos) << e;
  EXPECT_NE(e.find("test.toml:2"), std::string::npos) << e;
}

TEST(Scenario, WrongTypeIsNamed) {
  const std::string e = scenario_error("[sample]\nseed = \"one\"\n");
  EXPECT_NE(e.find("sample.seed"), std::string::npos) << e;
  EXPECT_NE(e.find("integer"), std::string::npos) << e;
}

TEST(Scenario, OutOfRangeNamesValueAndRange) {
  const std::string e = scenario_error("[contact]\nnormal_stiffness = -5.0\n");
  EXPECT_NE(e.find("contact.normal_stiffness"), std::string::npos) << e;
  EXPECT_NE(e.find("-5"), std::string::npos) << e;
  EXPECT_NE(e.find("> 0"), std::string::npos) << e;
  EXPECT_NE(e.find("N/m"), std::string::npos) << e;
}

TEST(Scenario, BadChoiceListsChoices) {
  const std::string e = scenario_error("[[stage]]\naxial_control = \"servo\"\n");
  EXPECT_NE(e.find("stage.axial_control"), std::string::npos) << e;
  EXPECT_NE(e.find("stress, velocity, fixed"), std::string::npos) << e;
}

TEST(Scenario, InconsistentDiametersAreRefused) {
  const std::string e = scenario_error("[sample]\ndiameter_min = 3e-3\ndiameter_max = 2e-3\n");
  EXPECT_NE(e.find("sample.diameter_min"), std::string::npos) << e;
}

TEST(Scenario, UnknownSectionAndSyntaxErrorsAreNamed) {
  EXPECT_NE(scenario_error("[contacts]\nx = 1\n").find("contacts"), std::string::npos);
  EXPECT_NE(scenario_error("[contact\n").find("syntax"), std::string::npos);
  EXPECT_NE(scenario_error("[stage]\nname = \"a\"\n").find("[[stage]]"), std::string::npos);
}

// The command line on bad files: non-zero exit, the problem on stderr, nothing written.
struct CliResult {
  int exit_code;
  std::string output;
};

CliResult run_cli(const std::string& arguments) {
  const std::string command = std::string(CREEPDEM_CLI) + " " + arguments + " 2>&1";
  std::string output;
  FILE* pipe = popen(command.c_str(), "r");
  std::array<char, 4096> buffer{};
  while (pipe && fgets(buffer.data(), buffer.size(), pipe)) output += buffer.data();
  const int status = pipe ? pclose(pipe) : -1;
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, output};
}

class CliBadInput : public ::testing::TestWithParam<std::array<const char*, 2>> {};

TEST_P(CliBadInput, FailsNamingTheProblemAndWritesNothing) {
  const auto [toml, expected] = GetParam();
  // One folder per case: ctest runs cases in parallel.
  const fs::path dir = fs::temp_directory_path() /
                       ("creepdem_bad_input_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
                        "_" + std::to_string(getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  {
    std::ofstream(dir / "bad.toml") << toml;
    std::ofstream(dir / "spheres.txt") << "0 0 0 0.001\n0.002 0 0 oops\n";
  }
  const fs::path out = dir / "out";
  const CliResult r = run_cli("run " + (dir / "bad.toml").string() + " --out " + out.string());
  EXPECT_NE(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find(expected), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(out)) << "output written for a bad input";
  fs::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(
    Files, CliBadInput,
    ::testing::Values(std::array<const char*, 2>{"[integration]\ndamping = 1.5\n", "integration.damping"},
                      std::array<const char*, 2>{"[output]\nevery_steps = 0\n", "output.every_steps"},
                      std::array<const char*, 2>{"[sample]\nporosity = true\n", "sample.porosity"},
                      std::array<const char*, 2>{"[servo]\nspeed = 1.0\n", "servo.speed"},
                      std::array<const char*, 2>{"[[stage]]\nmax_duration = 0\n", "stage.max_duration"},
                      std::array<const char*, 2>{"[sample]\nsource = \"file\"\nfile = \"spheres.txt\"\n",
                                                 "spheres.txt:2"},
                      std::array<const char*, 2>{"[sample]\nsource = \"file\"\nfile = \"missing.txt\"\n",
                                                 "missing.txt"}),
    [](const auto& case_info) { return "case" + std::to_string(case_info.index); });

TEST(Cli, VersionAndHelpKeys) {
  EXPECT_NE(run_cli("--version").output.find("creepdem"), std::string::npos);
  const CliResult keys = run_cli("--help-keys");
  EXPECT_EQ(keys.exit_code, 0);
  EXPECT_NE(keys.output.find("contact.normal_stiffness"), std::string::npos);
  EXPECT_NE(keys.output.find("N/m"), std::string::npos);
}

}  // namespace
}  // namespace creepdem

namespace creepdem {
// The lateral stress paths read their keys into the stage's controls; holding the lateral
// stress is refused under a path that sets it.
TEST(Scenario, LateralStressPathsReadTheirKeys) {
  const io::Scenario s = io::parse_scenario(
      "[[stage]]\nlateral_control = \"stress_ratio\"\nstress_ratio = 0.45\naxial_stress = 2e6\n"
      "stop_at_target_stress = true\n"
      "[[stage]]\nlateral_control = \"mean_stress\"\nmean_stress = 1.5e6\naxial_control = \"velocity\"\n",
      "paths", ".");
  const StageSettings k = StageSettings::from(s.stages[0]), p = StageSettings::from(s.stages[1]);
  EXPECT_EQ(k.controls[0].mode, WallControl::stress_ratio);
  EXPECT_EQ(k.controls[1].stress_ratio, 0.45);
  EXPECT_EQ(target_stress_of(k.controls[0], 2e6, 0.0), 0.45 * 2e6);
  EXPECT_EQ(p.controls[1].mode, WallControl::mean_stress);
  EXPECT_EQ(target_stress_of(p.controls[0], 3e6, 0.0), 0.75e6);  // (3 x 1.5 - 3) / 2 MPa
  EXPECT_NE(scenario_error("[[stage]]\nlateral_control = \"stress_ratio\"\nhold_lateral_stress = true\n")
                .find("'stage.hold_lateral_stress' = true needs stage.lateral_control = \"stress\""),
            std::string::npos);
  EXPECT_NE(scenario_error("[[stage]]\nstress_ratio = 0\n").find("stage.stress_ratio"), std::string::npos);
  // A target that varies in time: a ramp and a cycle on the axial stress, a ramp on the lateral.
  const io::Scenario varying = io::parse_scenario(
      "[[stage]]\naxial_stress = 1e6\naxial_stress_rate = 2e6\naxial_stress_amplitude = 1e5\n"
      "axial_stress_period = 0.04\nlateral_stress_rate = -1e6\n",
      "varying", ".");
  const StageSettings v = StageSettings::from(varying.stages[0]);
  EXPECT_DOUBLE_EQ(target_stress_of(v.controls[2], 0.0, 0.01), 1e6 + 2e6 * 0.01 + 1e5);  // a quarter period
  EXPECT_DOUBLE_EQ(target_stress_of(v.controls[0], 0.0, 0.01), 1e6 - 1e6 * 0.01);
  EXPECT_NE(scenario_error("[contact]\nfriction_law = \"rate_process\"\n[[stage]]\naxial_stress_rate = 1e6\n"
                     "rate_time_scale = 10\n")
                .find("cannot be combined with an accelerated stage"),
            std::string::npos);
}

namespace {

// Every scenario shipped in examples/ is valid against the registry as it is now.
TEST(Scenario, AcceleratedCreepNeedsTheEyringSlider) {
  // The paper mode's slip rates come from the dynamics, not from A: scaling A would not scale time.
  const std::string stage = "[[stage]]\nrate_time_scale = 10\n";
  EXPECT_NO_THROW(io::parse_scenario("[contact]\nfriction_law = \"rate_process\"\n" + stage, "ok", "."));
  try {
    io::parse_scenario("[contact]\nfriction_law = \"rate_process_paper\"\n" + stage, "paper", ".");
    ADD_FAILURE();
  } catch (const io::ScenarioError& e) {
    EXPECT_NE(std::string(e.what()).find("key 'stage.rate_time_scale' = 10 needs contact.friction_law = \"rate_process\""),
              std::string::npos) << e.what();
  }
  EXPECT_THROW(io::parse_scenario("[[stage]]\nrate_time_scale = 0.5\n", "below one", "."), io::ScenarioError);
}

TEST(Scenario, EveryExampleValidates) {
  int checked = 0, sweeps = 0;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(std::string(CREEPDEM_SOURCE_DIR) + "/examples")) {
    if (entry.path().extension() != ".toml") continue;
    // Sweep files (in examples/sweeps/, or named *_sweep.toml beside their scenario): each
    // expands into scenarios that validate.
    const std::string stem = entry.path().stem().string();
    const bool sweep = entry.path().parent_path().filename() == "sweeps" ||
                       (stem.size() > 6 && stem.compare(stem.size() - 6, 6, "_sweep") == 0);
    if (sweep) {
      EXPECT_GT(io::load_sweep(entry.path()).runs.size(), 1u) << entry.path();
      ++sweeps;
    } else {
      EXPECT_NO_THROW(io::load_scenario(entry.path())) << entry.path();
    }
    ++checked;
  }
  EXPECT_GE(checked, 15);
  EXPECT_GE(sweeps, 3);
}

}  // namespace
}  // namespace creepdem
