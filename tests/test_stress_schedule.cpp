// Stress schedules (stage.axial_stress_schedule, stage.lateral_stress_schedule): the target
// between and beyond the rows of a table, steps where a time repeats, the reader's errors, and
// a run refused before it writes anything when a schedule cannot be read.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "creepdem/io/schedule_file.hpp"
#include "creepdem/io/scenario.hpp"
#include "creepdem/protocol/run.hpp"

namespace creepdem {
namespace {

TEST(StressSchedule, LinearBetweenRowsAStepWhereATimeRepeatsAndHeldBeyondTheEnds) {
  const StressSchedule s = io::parse_stress_schedule("time_s,stress_Pa\n0.01,2e5\n0.02,3e5\n0.02,4e5\n0.03,4e5\n", "t");
  EXPECT_EQ(s.at(0.0), 2e5);     // before the first row: its stress
  EXPECT_EQ(s.at(0.01), 2e5);
  EXPECT_NEAR(s.at(0.015), 2.5e5, 1e-9);  // halfway: round-off of one interpolation
  EXPECT_EQ(s.at(0.02), 4e5);    // the step holds from its time
  EXPECT_NEAR(s.at(0.0199999), 3e5, 1.0);
  EXPECT_EQ(s.at(1.0), 4e5);     // after the last row: its stress
}

TEST(StressSchedule, ReadsBlanksCommentsAndOneRow) {
  const StressSchedule s = io::parse_stress_schedule("# stepped loading\n0 1.5e5  # start\n\n", "t");
  ASSERT_EQ(s.time.size(), 1u);
  EXPECT_EQ(s.at(5.0), 1.5e5);
}

// Each malformed table names its line and what to change.
TEST(StressSchedule, RefusesWhatIsNotAScheduleNamingTheLine) {
  const auto error_of = [](const std::string& text) {
    try {
      io::parse_stress_schedule(text, "schedule.csv");
    } catch (const std::runtime_error& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_NE(error_of("0,1e5\n0.02,2e5\n0.01,3e5\n").find("schedule.csv:3: time 0.01 s comes after 0.02 s"),
            std::string::npos);
  EXPECT_NE(error_of("0,1e5\n0.01,-2e5\n").find("schedule.csv:2: stress -200000 Pa is not allowed"), std::string::npos);
  EXPECT_NE(error_of("0,1e5,7\n").find("schedule.csv:1: expected two columns"), std::string::npos);
  EXPECT_NE(error_of("time,stress\n0,abc\n").find("schedule.csv:2:"), std::string::npos);
  EXPECT_NE(error_of("-1,1e5\n").find("before the stage's start"), std::string::npos);
  EXPECT_NE(error_of("time,stress\n").find("no rows"), std::string::npos);
}

// The schedule shipped with examples/stepped_loading.toml: two steps up, held, a ramp down.
TEST(StressSchedule, TheExampleScheduleReads) {
  const StressSchedule s = io::read_stress_schedule(std::string(CREEPDEM_SOURCE_DIR) + "/examples/stepped_loading.csv");
  EXPECT_EQ(s.at(0.005), 2e5);
  EXPECT_EQ(s.at(0.015), 3e5);
  EXPECT_EQ(s.at(0.025), 4e5);
  EXPECT_NEAR(s.at(0.035), 3e5, 1e-9);
  EXPECT_EQ(s.at(0.045), 2e5);
}

std::string scenario_with_schedule(const std::string& schedule_key, const std::string& controls) {
  return "[sample]\nlength_x = 0.008\nlength_y = 0.008\nlength_z = 0.016\nseed = 3\ngrowth_steps = 2000\n"
         "settle_steps = 500\n[output]\nprogress = \"never\"\n[[stage]]\nname = \"stepped\"\n" +
         controls + schedule_key + " = \"missing_schedule.csv\"\nmax_duration = 0.01\n";
}

// A schedule that cannot be read stops the run before its folder is made.
TEST(StressSchedule, AnUnreadableScheduleStopsTheRunBeforeItWrites) {
  const io::Scenario scenario =
      io::parse_scenario(scenario_with_schedule("axial_stress_schedule", "axial_control = \"stress\"\n"), "t", ".");
  const auto out = std::filesystem::temp_directory_path() / "creepdem_unreadable_schedule";
  std::filesystem::remove_all(out);
  std::ostringstream log;
  try {
    run_scenario(scenario, out, log);
    FAIL() << "ran";
  } catch (const io::ScenarioError& e) {
    EXPECT_NE(std::string(e.what()).find("stage.axial_stress_schedule"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("missing_schedule.csv"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(std::filesystem::exists(out));
}

TEST(StressSchedule, NeedsAStressControlledAxisAndNoOtherTimeVaryingTarget) {
  const auto refused = [](const std::string& text, const std::string& words) {
    try {
      io::parse_scenario(text, "t", ".");
    } catch (const io::ScenarioError& e) {
      return std::string(e.what()).find(words) != std::string::npos;
    }
    return false;
  };
  EXPECT_TRUE(refused(scenario_with_schedule("axial_stress_schedule", "axial_control = \"velocity\"\n"),
                      "needs stage.axial_control = \"stress\""));
  EXPECT_TRUE(refused(scenario_with_schedule("lateral_stress_schedule", "lateral_control = \"fixed\"\n"),
                      "needs stage.lateral_control = \"stress\""));
  EXPECT_TRUE(refused(scenario_with_schedule("axial_stress_schedule",
                                             "axial_control = \"stress\"\naxial_stress_amplitude = 1e4\n"),
                      "other time-varying targets"));
  EXPECT_TRUE(refused(scenario_with_schedule("axial_stress_schedule", "axial_control = \"stress\"\nhold_axial_stress = true\n"),
                      "exclude each other"));
}

}  // namespace
}  // namespace creepdem
