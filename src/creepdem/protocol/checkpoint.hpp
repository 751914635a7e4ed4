#pragma once
// A run's checkpoint: everything needed to go on with a scenario from one of its stages'
// checks as if it had never stopped: a resumed run equals an uninterrupted one, bit for bit.
// One binary file, written whole or not at all, for the machine that wrote it.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "creepdem/protocol/stage.hpp"
#include "creepdem/simulation/system.hpp"

namespace creepdem {

struct StageReport {
  std::string name;
  StageOutcome outcome;
};

// What the run has done and written so far, beside the system's state.
struct RunProgress {
  std::string scenario_toml;          // the resolved scenario it ran (config.toml)
  std::size_t stage = 0;              // the stage under way
  StageProgress within_stage;         // where that stage stands
  StrainReference reference;          // what strains are measured from
  std::optional<Measurement> previous_row;  // the last row written, for the next row's strain rate
  std::vector<StageReport> finished;  // the stages before
  // Bytes of timeseries.csv.part and creep_rates.csv.part written so far (the files stay).
  std::uint64_t timeseries_bytes = 0, creep_rates_bytes = 0;
  // Their CRC-32s (none in a checkpoint of format 4, which had no checksums).
  std::optional<std::uint32_t> timeseries_crc32, creep_rates_crc32;
  std::string log;                    // run.log so far
  std::vector<double> snapshot_times;  // s, of the ParaView snapshots written so far
};

// The checkpoint's place in a run folder.
std::filesystem::path checkpoint_path(const std::filesystem::path& output_directory);

void write_checkpoint(const std::filesystem::path& file, const RunProgress& run, const System& system);

// Reads a checkpoint into `run` and `system` (whose contact model comes from the scenario).
// Throws std::runtime_error naming the file if it is missing, from another build's format or
// machine, or damaged (its CRC-32 does not match its content). Reads format 4 too (without
// checksums), so that runs stopped by creepdem 0.1.0 go on.
void read_checkpoint(const std::filesystem::path& file, RunProgress& run, System& system);

}  // namespace creepdem
