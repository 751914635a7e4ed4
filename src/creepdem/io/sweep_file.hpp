#pragma once
// A sweep: one base scenario run again with some of its keys set to each combination of listed
// values (stress levels, activation energies, seeds...). The sweep file names the scenario and
// the values:
//
//   scenario = "creep.toml"              # relative to the sweep file
//   combine = "product"                  # every combination; "zip": the k-th value of each
//   [values]
//   "contact.activation_energy" = [105e3, 140e3]
//   "stage.creep.temperature" = [293.0, 313.0]   # stage keys: stage.NAME.key or stage.N.key
//
// Stage keys name the stage by its stage.name or its number in stages.csv (from 0).
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "creepdem/io/scenario.hpp"

namespace creepdem::io {

struct SweepSetting {
  std::string key;    // as in the sweep file
  std::string value;  // as written in outputs (strings without quotes)
};

struct SweepRun {
  std::size_t index = 0;
  std::string folder;                 // run_NNN, under the sweep's output folder
  std::vector<SweepSetting> settings; // one a swept key, in the sweep file's order
  Scenario scenario;                  // the base scenario with them set, checked
};

struct SweepPlan {
  std::vector<std::string> keys;  // the swept keys, in the sweep file's order
  std::vector<SweepRun> runs;
};

// Reads and expands a sweep; throws ScenarioError naming the sweep file, the key and what is
// wrong (an unknown key or stage, an empty list, lists of different lengths for "zip", a value
// the key does not allow, with the run it makes).
SweepPlan parse_sweep(std::string_view text, std::string_view source_name, const std::filesystem::path& base_directory);
SweepPlan load_sweep(const std::filesystem::path& file);

}  // namespace creepdem::io
