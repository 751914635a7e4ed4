// Scenario files mutated at random from small working ones (a key deleted, a value replaced by
// an extreme, non-finite or mistyped one, a line doubled, the text cut short): each must end in
// a clean error naming what is wrong or in a run whose outputs are finite, never a crash, a
// hang, an exception without a message or NaN in an output. Seeded, so a failure repeats.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdlib>
#include <iostream>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "creepdem/io/scenario.hpp"
#include "creepdem/protocol/random.hpp"
#include "creepdem/protocol/run.hpp"
#include "files.hpp"

namespace fs = std::filesystem;
using namespace creepdem;

namespace {

std::vector<std::string> bases() {
  const std::string packing = std::string("[sample]\nsource = \"file\"\nfile = \"") + CREEPDEM_SOURCE_DIR +
                              "/examples/small_packing.csv\"\n";
  return {
      packing + "[output]\nevery_steps = 100\nprogress = \"never\"\n[[stage]]\nname = \"isotropic\"\naxial_stress = 2e5\n"
                "lateral_stress = 2e5\nstop_at_target_stress = true\nmax_duration = 0.2\n",
      "[sample]\nsource = \"generate\"\nlength_x = 0.008\nlength_y = 0.008\nlength_z = 0.016\nseed = 7\n"
      "growth_steps = 1000\nsettle_steps = 200\nporosity = 0.4\ndiameter_min = 0.0015\ndiameter_max = 0.002\n"
      "[output]\nevery_steps = 100\nprogress = \"never\"\n[[stage]]\nname = \"isotropic\"\nstop_at_target_stress = true\n"
      "max_duration = 0.2\n",
      packing + "[contact]\nfriction_law = \"rate_process\"\ntemperature = 293.0\nactivation_energy = 105e3\n"
                "[output]\nevery_steps = 100\nprogress = \"never\"\ncheckpoint_every_steps = 300\n"
                "[[stage]]\nname = \"triaxial\"\naxial_control = \"velocity\"\naxial_velocity = 0.002\nzero_strain = true\n"
                "max_duration = 1e-4\n[[stage]]\nname = \"creep\"\nhold_axial_stress = true\nauto_acceleration = true\n"
                "max_physical_duration = 0.1\nstop_at_creep_failure = true\nmax_duration = 1e-4\n",
      packing + "[contact]\nfriction_law = \"rate_process_paper\"\ninitial_friction_coefficient = 0.5\n"
                "[integration]\ndamping = 0.7\n[output]\nevery_steps = 100\nprogress = \"never\"\n"
                "[[stage]]\nname = \"shear\"\naxial_control = \"velocity\"\naxial_velocity = 0.001\n"
                "stop_axial_strain = 0.001\nmax_duration = 1e-4\nreset_friction_state = true\n",
  };
}

const char* const replacements[] = {"1e300", "-1e300", "0",    "-1",       "nan",   "inf",     "-inf", "1e-300",
                                    "\"x\"", "true",   "[1,2]", "",        "0.5",   "1e9",     "-0.5", "2",
                                    "\"stress\"", "\"velocity\"", "\"fixed\"", "\"rate_process\"", "1e-12", "4e-7"};

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

std::string mutated(const std::string& base, Random& random) {
  std::vector<std::string> lines = lines_of(base);
  const auto pick = [&](std::size_t n) { return static_cast<std::size_t>(random.uniform() * static_cast<double>(n)); };
  const int operations = 1 + static_cast<int>(pick(3));
  for (int k = 0; k < operations && !lines.empty(); ++k) {
    const std::size_t at = pick(lines.size());
    const std::size_t equals = lines[at].find(" = ");
    switch (pick(5)) {
      case 0: lines.erase(lines.begin() + static_cast<std::ptrdiff_t>(at)); break;
      case 1:
      case 2:
        if (equals != std::string::npos)
          lines[at] = lines[at].substr(0, equals + 3) + replacements[pick(std::size(replacements))];
        break;
      case 3: lines.insert(lines.begin() + static_cast<std::ptrdiff_t>(at), lines[at]); break;
      default: lines.insert(lines.begin() + static_cast<std::ptrdiff_t>(at), "unknown_key = 1"); break;
    }
  }
  std::string text;
  for (const std::string& line : lines) text += line + "\n";
  if (pick(6) == 0) text.resize(pick(text.size() + 1));  // cut short
  return text;
}

bool finite_text(const fs::path& file) {
  const std::string bytes = test::read_bytes(file);
  return bytes.find("nan") == std::string::npos && bytes.find("inf") == std::string::npos;
}

}  // namespace

TEST(Fuzz, MutatedScenariosParseOrFailWithAMessage) {
  Random random(2026);
  const std::vector<std::string> texts = bases();
  int accepted = 0, refused = 0;
  for (int k = 0; k < 3000; ++k) {
    const std::string text = mutated(texts[static_cast<std::size_t>(k) % texts.size()], random);
    try {
      io::parse_scenario(text, "mutant", ".");
      ++accepted;
    } catch (const io::ScenarioError& e) {
      EXPECT_GT(std::string(e.what()).size(), 20u) << text;
      ++refused;
    }
  }
  EXPECT_EQ(accepted + refused, 3000);
  EXPECT_GT(accepted, 300);  // the mutations leave enough valid scenarios to run below
  EXPECT_GT(refused, 300);
}

// Valid mutants run, their stages cut to 2e-4 s, growth to 1000 steps and wall time to 3 s
// (a time-bounded stop is a fine ending): every one ends cleanly, and a finished one's tables
// are finite. 48 runs in CI; CREEPDEM_FUZZ_RUNS=N (and CREEPDEM_FUZZ_SEED) for a longer search.
TEST(Fuzz, MutatedScenariosRunToAFiniteEndOrACleanError) {
  const char* wanted = std::getenv("CREEPDEM_FUZZ_RUNS");
  const char* seed = std::getenv("CREEPDEM_FUZZ_SEED");
  const int wanted_runs = wanted ? std::atoi(wanted) : 48;
  Random random(seed ? std::strtoull(seed, nullptr, 10) : 7);
  const std::vector<std::string> texts = bases();
  const fs::path dir = test::scratch("fuzz_runs");
  int runs = 0, finished = 0, stopped = 0, errors = 0;
  for (int k = 0; runs < wanted_runs && k < 100 * wanted_runs; ++k) {
    const std::string text = mutated(texts[static_cast<std::size_t>(k) % texts.size()], random);
    io::Scenario scenario;
    try {
      scenario = io::parse_scenario(text, "mutant", ".");
    } catch (const io::ScenarioError&) {
      continue;
    }
    io::ParameterSet& g = scenario.global;
    g.set("sample.growth_steps", std::min(g.integer("sample.growth_steps"), 1000L));
    g.set("sample.settle_steps", std::min(g.integer("sample.settle_steps"), 200L));
    g.set("output.progress", std::string("never"));
    if (g.integer("output.snapshot_every_steps") > 0)
      g.set("output.snapshot_every_steps", std::max(g.integer("output.snapshot_every_steps"), 200L));
    for (io::ParameterSet& stage : scenario.stages)
      stage.set("stage.max_duration", std::min(stage.real("stage.max_duration"), 2e-4));
    ++runs;
    RunOptions bounded;
    bounded.stop_after_seconds = 3.0;
    std::ostringstream log;
    const fs::path out = dir / ("run_" + std::to_string(k));
    const auto started = std::chrono::steady_clock::now();
    try {
      const RunResult result = run_scenario(scenario, out, log, bounded);
      if (result.finished) {
        ++finished;
        EXPECT_TRUE(finite_text(out / "stages.csv")) << text;
        EXPECT_TRUE(finite_text(out / "timeseries.csv")) << text;
      } else {
        ++stopped;
      }
    } catch (const std::exception& e) {
      ++errors;
      EXPECT_GT(std::string(e.what()).size(), 20u) << text;
      if (wanted) std::cout << "clean error: " << e.what() << "\n";
    }
    // 3 s of stages, growth of at most 1000 steps of at most a few thousand spheres.
    EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count(), 30.0) << text;
  }
  EXPECT_EQ(runs, wanted_runs);
  EXPECT_GT(finished, wanted_runs / 5);
  std::cout << "fuzzed runs: " << runs << " (" << finished << " finished, " << stopped << " stopped at 3 s, " << errors
            << " clean errors)\n";
  fs::remove_all(dir);
}
