#pragma once
// A scenario: TOML text resolved against the key registry into global and per-stage values.
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "creepdem/io/parameters.hpp"

namespace creepdem::io {

struct Scenario {
  ParameterSet global;              // sample.*, contact.*, integration.*, servo.*, output.*
  std::vector<ParameterSet> stages; // stage.* for each [[stage]], in order
  std::filesystem::path base_directory;  // relative file names resolve against this
};

// Parses and validates; throws ScenarioError naming the key, the value and what is allowed.
Scenario parse_scenario(std::string_view toml_text, std::string_view source_name,
                        const std::filesystem::path& base_directory);
Scenario load_scenario(const std::filesystem::path& file);

// The rules between keys that parse_scenario checks (for a scenario changed after parsing);
// throws ScenarioError naming `source_name`.
void check_consistency_of(const Scenario& scenario, std::string_view source_name);

// The built-in default: the Table 1 sample compressed isotropically to 1 MPa.
std::string_view default_scenario_text();

// Every resolved value as TOML, so a run folder records exactly what ran.
std::string resolved_scenario_toml(const Scenario& scenario);

// True where a resolved scenario saved by a run (config.toml, a checkpoint's) is `resolved_toml`:
// the same text, or, written by a version with fewer keys, the same once read by this one (the
// keys it lacks at their defaults, which keep the behaviour of the version that wrote it, or,
// for stage.scale_start_time in an automatic stage, at 0, the behaviour before that key).
bool same_resolved_scenario(const std::string& saved_toml, const std::string& resolved_toml);
// The saved scenario as this version reads it, resolved (itself if this version cannot read it).
std::string saved_scenario_as_read(const std::string& saved_toml);

}  // namespace creepdem::io
