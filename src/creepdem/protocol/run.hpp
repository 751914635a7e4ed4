#pragma once
// A whole scenario: build or load the sample, run its stages, write the run folder.
#include <filesystem>
#include <functional>
#include <iosfwd>
#include <optional>
#include <vector>

#include "creepdem/io/scenario.hpp"
#include "creepdem/protocol/checkpoint.hpp"
#include "creepdem/protocol/stage.hpp"
#include "creepdem/protocol/system_setup.hpp"
#include "creepdem/simulation/system.hpp"

namespace creepdem {

struct RunOptions {
  // Go on from the checkpoint in the output folder, which must have been written for the same
  // scenario: the outputs are then those of a run that never stopped (run.log aside).
  bool resume = false;
  // Wall seconds after which the run stops at its next stop check (every 100 steps), writing a
  // checkpoint there, to be resumed later (batch queues).
  std::optional<double> stop_after_seconds;
  // Asked at each stop check (every 100 steps): true stops the run there with a checkpoint, as
  // stop_after_seconds does (an interrupt from Python, say).
  std::function<bool()> stop_requested;
};

struct RunResult {
  std::vector<StageReport> stages;  // those finished
  bool finished = true;             // false: stopped at a checkpoint (stop_after_seconds)
};

// Runs everything and writes into `output_directory`: config.toml (resolved scenario),
// timeseries.csv, creep_rates.csv, stages.csv, final_state.csv and run.log, every file whole
// or not at all; checkpoint.bin every output.checkpoint_every_steps steps of a stage while it
// runs, removed when the run ends; ParaView snapshots (paraview/, snapshots.pvd) every
// output.snapshot_every_steps steps if set.
RunResult run_scenario(const io::Scenario& scenario, const std::filesystem::path& output_directory, std::ostream& log,
                       const RunOptions& options = {});

}  // namespace creepdem
