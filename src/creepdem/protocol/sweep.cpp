#include "creepdem/protocol/sweep.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <ostream>
#include <sstream>

#include "creepdem/io/atomic_file.hpp"
#include "creepdem/io/folder_lock.hpp"
#include "creepdem/protocol/run.hpp"

namespace creepdem {
namespace {

constexpr const char* outcome_columns =
    "status,stages,last_stage,end,time_s,p_Pa,q_Pa,axial_strain,volumetric_strain,porosity,creep_slope_m,physical_time_s";
constexpr const char* row_file = "sweep_row.csv";  // in a run's folder once it has finished
constexpr const char* claim_file = ".creepdem-sweep.claim";  // held by the process running the run

// The row of a run finished before for this scenario, if its folder is whole: the row, the
// same resolved scenario, every table, and no checkpoint (a run that did not end).
std::optional<std::string> finished_before(const std::filesystem::path& folder, const io::Scenario& scenario) {
  const std::optional<std::string> row = io::read_whole_file(folder / row_file);
  const std::optional<std::string> saved = io::read_whole_file(folder / "config.toml");
  if (!row || !saved || !io::same_resolved_scenario(*saved, io::resolved_scenario_toml(scenario))) return std::nullopt;
  for (const char* table : {"timeseries.csv", "creep_rates.csv", "stages.csv", "run.log"})
    if (!std::filesystem::exists(folder / table)) return std::nullopt;
  if (std::filesystem::exists(folder / "checkpoint.bin")) return std::nullopt;
  return row;
}

std::string row_start(const io::SweepRun& run) {
  std::string row = fmt::format("{},{}", run.index, run.folder);
  for (const io::SweepSetting& s : run.settings) row += "," + s.value;
  return row;
}

std::string finished_row(const io::SweepRun& run, const RunResult& result) {
  if (result.stages.empty()) return fmt::format("{},finished,0,,,0,,,,,,,0\n", row_start(run));
  const StageReport& last = result.stages.back();
  const Measurement& m = last.outcome.last;
  double time = 0.0, physical_time = 0.0;
  for (const StageReport& r : result.stages) {
    time += r.outcome.duration;
    physical_time += r.outcome.physical_duration;
  }
  return fmt::format("{},finished,{},{},{},{},{},{},{},{},{},{},{}\n", row_start(run), result.stages.size(), last.name,
                     to_string(last.outcome.end), time, m.mean_stress, m.deviator_stress, m.axial_strain,
                     m.volumetric_strain, m.porosity, analysis::log_log_slope(last.outcome.creep_rates()), physical_time);
}

// A run without an outcome: failed, stopped at a checkpoint, or not begun.
std::string unfinished_row(const io::SweepRun& run, const char* status) {
  return fmt::format("{},{},,,,,,,,,,,\n", row_start(run), status);
}

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// The run as the sweep runs it: no progress line (runs side by side would garble the terminal).
io::Scenario as_swept(const io::SweepRun& run) {
  io::Scenario scenario = run.scenario;
  scenario.global.set("output.progress", std::string("never"));
  return scenario;
}

}  // namespace

std::string sweep_table_header(const io::SweepPlan& plan) {
  std::string header = "run,folder";
  for (const std::string& key : plan.keys) header += "," + key;
  return header + "," + outcome_columns + "\n";
}

std::vector<std::string> run_sweep_share(const io::SweepPlan& plan, const std::filesystem::path& output_directory,
                                         std::size_t first_run, const SweepOptions& options, std::ostream& log) {
  std::vector<std::string> rows;
  const auto share_started = std::chrono::steady_clock::now();
  bool begun = false;  // the first run a share begins always begins, so that each call makes way
  const std::size_t count = plan.runs.size();
  for (std::size_t offset = 0; offset < count; ++offset) {
    const io::SweepRun& run = plan.runs[(first_run + offset) % count];
    const io::Scenario scenario = as_swept(run);
    const std::filesystem::path folder = output_directory / run.folder;
    if (const std::optional<std::string> kept_row = finished_before(folder, scenario)) {
      rows.push_back(*kept_row);
      log << fmt::format("{}: finished before, kept\n", run.folder) << std::flush;
      continue;
    }
    std::filesystem::create_directories(folder);
    std::optional<io::FolderLock> claim;
    std::string stale_claim;
    try {
      claim.emplace(folder, stale_claim, claim_file);
    } catch (const std::exception&) {
      log << fmt::format("{}: passed over: another process has claimed it\n", run.folder) << std::flush;
      continue;
    }
    // Finished by another process between the look above and the claim.
    if (const std::optional<std::string> kept_row = finished_before(folder, scenario)) {
      rows.push_back(*kept_row);
      continue;
    }
    RunOptions run_options;
    run_options.resume = options.resume && std::filesystem::exists(checkpoint_path(folder));
    if (options.stop_after_seconds) {
      const double left = *options.stop_after_seconds - seconds_since(share_started);
      if (left <= 0.0 && begun) {
        rows.push_back(unfinished_row(run, "pending"));
        log << fmt::format("{}: not begun (--stop-after reached)\n", run.folder) << std::flush;
        continue;
      }
      run_options.stop_after_seconds = std::max(left, 0.0);
    }
    begun = true;
    const auto started = std::chrono::steady_clock::now();
    try {
      std::ostringstream run_log;  // each run's log is its run.log
      const RunResult result = run_scenario(scenario, folder, run_log, run_options);
      const char* resumed = run_options.resume ? " (resumed)" : "";
      if (!result.finished) {
        rows.push_back(unfinished_row(run, "stopped"));
        log << fmt::format("{}: stopped with a checkpoint after {:.1f} s{}\n", run.folder, seconds_since(started),
                           resumed)
            << std::flush;
        continue;
      }
      rows.push_back(finished_row(run, result));
      io::write_file_atomically(folder / row_file, rows.back());
      log << fmt::format("{}: {} stages in {:.1f} s{}\n", run.folder, result.stages.size(), seconds_since(started),
                         resumed)
          << std::flush;
    } catch (const std::exception& e) {
      rows.push_back(unfinished_row(run, "failed"));
      log << fmt::format("{}: failed: {}\n", run.folder, e.what()) << std::flush;
    }
  }
  return rows;
}

std::vector<std::string> one_row_a_run(std::vector<std::string> rows) {
  // Each row begins with its run's index; a finished row sorts first among a run's rows.
  const auto finished = [](const std::string& row) { return row.find(",finished,") != std::string::npos; };
  std::sort(rows.begin(), rows.end(), [&](const std::string& a, const std::string& b) {
    const unsigned long ia = std::stoul(a), ib = std::stoul(b);
    return ia != ib ? ia < ib : finished(a) > finished(b);
  });
  std::vector<std::string> kept;
  for (std::string& row : rows)
    if (kept.empty() || std::stoul(row) != std::stoul(kept.back())) kept.push_back(std::move(row));
  return kept;
}

void write_sweep_table(const io::SweepPlan& plan, const std::filesystem::path& output_directory,
                       const std::vector<std::string>& rows) {
  std::string table = sweep_table_header(plan);
  for (const std::string& row : one_row_a_run(rows)) table += row;
  std::filesystem::create_directories(output_directory);
  io::write_file_atomically(output_directory / "sweep.csv", table);
}

}  // namespace creepdem
