#include "creepdem/protocol/run.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <optional>
#include <sstream>
#include <vector>

#include "creepdem/integrate/integrator.hpp"
#include "creepdem/io/atomic_file.hpp"
#include "creepdem/io/contact_file.hpp"
#include "creepdem/io/folder_lock.hpp"
#include "creepdem/io/paraview.hpp"
#include "creepdem/io/sphere_file.hpp"
#include "creepdem/io/timeseries.hpp"
#include "creepdem/protocol/run_log.hpp"
#include "creepdem/protocol/stage_tables.hpp"

namespace creepdem {
namespace {

constexpr const char* snapshot_folder = "paraview";  // in the run folder

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

// The first line where two scenario texts differ, for the error of a resume that does not match.
std::string first_difference(const std::string& a, const std::string& b) {
  std::istringstream in_a(a), in_b(b);
  std::string line_a, line_b;
  for (int line = 1;; ++line) {
    const bool more_a = static_cast<bool>(std::getline(in_a, line_a));
    const bool more_b = static_cast<bool>(std::getline(in_b, line_b));
    if (!more_a && !more_b) return "none";
    if (!more_a || !more_b || line_a != line_b)
      return fmt::format("line {}: '{}' against '{}'", line, more_a ? line_a : "(end)", more_b ? line_b : "(end)");
  }
}

// The system and what the run had done, from the checkpoint in `output_directory`.
System resumed_system(const io::Scenario& scenario, const std::string& scenario_toml,
                      const std::filesystem::path& output_directory, RunProgress& saved) {
  System system;
  system.model = contact_model_from(scenario.global);
  system.periodic = scenario.global.text("sample.boundary") == "periodic";  // the lists need the images
  read_checkpoint(checkpoint_path(output_directory), saved, system);
  if (!io::same_resolved_scenario(saved.scenario_toml, scenario_toml))
    throw std::runtime_error(fmt::format(
        "cannot resume in '{}': its checkpoint is of another scenario (resolved, first difference at {}); "
        "resume with the scenario it was started with",
        output_directory.string(), first_difference(io::saved_scenario_as_read(saved.scenario_toml), scenario_toml)));
  if (saved.stage >= scenario.stages.size())
    throw std::runtime_error(fmt::format("checkpoint in '{}': stage {} of {}", output_directory.string(), saved.stage,
                                         scenario.stages.size()));
  return system;
}

// A fresh run's folder holds its own outputs only: what an earlier run left (a final state
// this run may not write, an unfinished run's checkpoint and partial files, snapshots) goes.
void remove_earlier_outputs(const std::filesystem::path& output_directory, RunLog& log) {
  std::vector<std::string> removed;
  for (const char* name : {"config.toml", "timeseries.csv", "creep_rates.csv", "stages.csv", "final_state.csv",
                           "final_contacts.csv", "run.log", "snapshots.pvd", "sweep_row.csv", "checkpoint.bin",
                           "timeseries.csv.part", "creep_rates.csv.part", "stages.csv.part", "checkpoint.bin.part"}) {
    std::error_code ignored;
    if (std::filesystem::remove(output_directory / name, ignored)) removed.push_back(name);
  }
  if (const int snapshots = io::remove_snapshots(output_directory / snapshot_folder); snapshots > 0)
    removed.push_back(fmt::format("{} snapshot files in {}/", snapshots, snapshot_folder));
  if (!removed.empty())
    log.write(fmt::format("note: removed what an earlier run left in {}: {}\n", output_directory.string(),
                          fmt::join(removed, ", ")));
}

// A run of a scenario into its folder: opened afresh or from its checkpoint, then stage after
// stage, each writing its rows, its checkpoints and its log lines, then closed with the final
// files. What the stages share (the system, the open files, the finished stages' reports) is
// held here.
class ScenarioRun {
 public:
  ScenarioRun(const io::Scenario& scenario, const std::filesystem::path& folder, std::ostream& out,
              const RunOptions& options)
      : scenario_(scenario),
        g_(scenario.global),
        folder_(folder),
        options_(options),
        log_(out),
        scenario_toml_(io::resolved_scenario_toml(scenario)) {
    // Every stage's settings, its schedule files read, before anything is written.
    for (const io::ParameterSet& stage : scenario.stages)
      stages_.push_back(StageSettings::from(stage, scenario.base_directory));
  }

  // The system built or resumed, the folder locked and its outputs opened.
  void open();
  // The stage at index k run to its end; false where it stopped at a checkpoint.
  bool run_stage_at(std::size_t k);
  std::size_t first_stage() const { return options_.resume ? saved_.stage : 0; }
  // Every file written whole: the run ended.
  RunResult finish();
  RunResult stopped() const { return {reports_, false}; }

 private:
  Recorder recorder_for(io::RowContext& row, std::optional<Measurement>& previous);
  CheckpointHook checkpoints_for(std::size_t k, const std::optional<Measurement>& previous);
  void write_snapshot();
  // Asked once per check; once true it stays true (the stop it asked for is under way).
  bool stop_now();
  std::optional<StageOutcome> run_guarded(const StageSettings& stage, const Recorder& recorder,
                                          const CheckpointHook& checkpoints, const StageProgress* resume_from);
  void log_stage_end(std::size_t k, const StageSettings& stage, const StageOutcome& outcome,
                     const StageProgress* resume_from, const laws::RateProcessInputs& rate_before,
                     const std::vector<BlockPhaseSeconds>& phases_before, Clock::time_point started);

  const io::Scenario& scenario_;
  const io::ParameterSet& g_;
  const std::filesystem::path folder_;
  const RunOptions& options_;
  RunLog log_;
  const std::string scenario_toml_;
  std::vector<StageSettings> stages_;
  RunProgress saved_;
  System system_;
  std::optional<io::FolderLock> lock_;
  ServoSettings servo_;
  StrainReference reference_;
  std::optional<io::Progress> progress_;
  std::optional<io::AtomicFile> timeseries_, rates_;
  std::vector<StageReport> reports_;
  // ParaView snapshots, numbered in order; a stage's start repeats the state its predecessor
  // ended in, and is not written twice.
  std::vector<double> snapshot_times_;
  Clock::time_point started_ = Clock::now(), last_checkpoint_ = started_;
  bool stopping_ = false;
};

void ScenarioRun::open() {
  std::string stale_lock;
  if (options_.resume) {
    lock_.emplace(folder_, stale_lock);
    system_ = resumed_system(scenario_, scenario_toml_, folder_, saved_);
    log_.continue_from(saved_.log);
    log_.write(fmt::format("resumed from {} in stage {} '{}' after {} of its steps, t = {:.6g} s\n",
                           checkpoint_path(folder_).string(), saved_.stage,
                           stages_[saved_.stage].name, saved_.within_stage.step,
                           system_.time));
  } else {
    if (std::filesystem::exists(checkpoint_path(folder_)))
      log_.write(fmt::format("note: {} holds the checkpoint of a run that did not end; this run starts afresh "
                             "and removes it (--resume goes on from it instead)\n",
                             folder_.string()));
    std::ostringstream setup;
    system_ = make_system(scenario_, setup);  // a sample file's errors first
    check_runnable(scenario_, system_.time_step);
    log_.write(setup.str());
    std::filesystem::create_directories(folder_);
    lock_.emplace(folder_, stale_lock);
    remove_earlier_outputs(folder_, log_);
    io::write_file_atomically(folder_ / "config.toml", scenario_toml_);
  }
  if (!stale_lock.empty()) log_.write(stale_lock);
  servo_ = {g_.real("servo.gain_factor"), g_.real("servo.max_wall_speed"),
            g_.optional_real("servo.time_constant").value_or(0.0)};
  reference_ = options_.resume ? saved_.reference : StrainReference::of(system_.walls.box, system_.tilt);
  progress_.emplace(g_.text("output.progress"));
  // A resumed run goes on with the partial files the stopped one left, cut back to its checkpoint.
  if (options_.resume) {
    timeseries_.emplace(folder_ / "timeseries.csv", saved_.timeseries_bytes, saved_.timeseries_crc32);
    rates_.emplace(folder_ / "creep_rates.csv", saved_.creep_rates_bytes, saved_.creep_rates_crc32);
    reports_ = saved_.finished;
    snapshot_times_ = saved_.snapshot_times;
  } else {
    timeseries_.emplace(folder_ / "timeseries.csv");
    rates_.emplace(folder_ / "creep_rates.csv");
    timeseries_->write(io::timeseries_header(system_.periodic));
    rates_->write(creep_rates_header(system_.periodic));
  }
  started_ = last_checkpoint_ = Clock::now();
}

void ScenarioRun::write_snapshot() {
  if (!snapshot_times_.empty() && snapshot_times_.back() == system_.time) return;
  io::write_snapshot(folder_ / snapshot_folder, static_cast<long>(snapshot_times_.size()), system_);
  snapshot_times_.push_back(system_.time);
  io::write_snapshot_collection(folder_ / "snapshots.pvd", snapshot_folder, snapshot_times_);
}

bool ScenarioRun::stop_now() {
  stopping_ = stopping_ || (options_.stop_after_seconds && seconds_since(started_) >= *options_.stop_after_seconds) ||
              (options_.stop_requested && options_.stop_requested());
  return stopping_;
}

// The stage's rows into timeseries.csv, each with its strain rate since the row before.
Recorder ScenarioRun::recorder_for(io::RowContext& row, std::optional<Measurement>& previous) {
  return {g_.integer("output.every_steps"), {g_.real("output.sliding_speed_threshold")},
          [this, &row, &previous](const Measurement& m, const StageClock& clock) {
            row.rate_time_scale = clock.rate_time_scale;
            row.physical_time_in_stage = clock.physical_time;
            row.inertial_number = clock.inertial_number;
            row.axial_strain_rate = previous && m.time > previous->time
                                        ? (m.axial_strain - previous->axial_strain) / (m.time - previous->time)
                                        : 0.0;
            timeseries_->write(io::timeseries_row(m, row));
            previous = m;
          },
          g_.integer("output.snapshot_every_steps"), [this] { write_snapshot(); }};
}

CheckpointHook ScenarioRun::checkpoints_for(std::size_t k, const std::optional<Measurement>& previous) {
  CheckpointHook checkpoints;
  checkpoints.every_steps = g_.integer("output.checkpoint_every_steps");
  const double every_seconds = g_.real("output.checkpoint_every_seconds");
  // A stop after a wall time is a checkpoint due then, whatever the intervals.
  checkpoints.due_by_time = [this, every_seconds] {
    return (every_seconds > 0.0 && seconds_since(last_checkpoint_) >= every_seconds) || stop_now();
  };
  checkpoints.save = [this, k, &previous](const StageProgress& now) {
    write_checkpoint(checkpoint_path(folder_),
                     {scenario_toml_, k, now, reference_, previous, reports_, timeseries_->flushed_size(),
                      rates_->flushed_size(), timeseries_->checksum(), rates_->checksum(), log_.text(),
                      snapshot_times_},
                     system_);
    last_checkpoint_ = Clock::now();
    return !stop_now();
  };
  return checkpoints;
}

// The stage run; on an error, what is written stays readable and run.log says what went wrong.
std::optional<StageOutcome> ScenarioRun::run_guarded(const StageSettings& stage, const Recorder& recorder,
                                                     const CheckpointHook& checkpoints,
                                                     const StageProgress* resume_from) {
  try {
    return run_stage(system_, stage, servo_, reference_, recorder, *progress_, checkpoints, resume_from);
  } catch (const PhysicsError& e) {
    // The rows so far stay, in their .part files; run.log says what went wrong.
    timeseries_->keep_partial();
    rates_->keep_partial();
    log_.write(fmt::format("error: {}\n", e.what()));
    write_stage_table(folder_ / "stages.csv", scenario_, reports_, stage.name);
    io::write_file_atomically(folder_ / "run.log", log_.text());
    throw;
  } catch (const std::exception& e) {
    // A write that failed (a full disk): the last checkpoint and the rows it counts stay, so
    // that --resume goes on once the cause is gone.
    timeseries_->keep_partial();
    rates_->keep_partial();
    log_.write(fmt::format("error: {}\n", e.what()));
    try {
      io::write_file_atomically(folder_ / "run.log", log_.text());
    } catch (const std::exception&) {  // the disk that failed may refuse this too
    }
    throw;
  }
}

void ScenarioRun::log_stage_end(std::size_t k, const StageSettings& stage, const StageOutcome& outcome,
                                const StageProgress* resume_from, const laws::RateProcessInputs& rate_before,
                                const std::vector<BlockPhaseSeconds>& phases_before, Clock::time_point started) {
  // A resumed stage set its rate process before the checkpoint: said again here.
  const bool rate_set_here = resume_from && (stage.temperature || stage.activation_energy);
  const laws::RateProcessInputs rate_after = laws::rate_inputs_of(system_.model.friction_values);
  if (laws::thermally_activated(system_.model) &&
      (rate_set_here || rate_before.temperature != rate_after.temperature ||
       rate_before.activation_energy != rate_after.activation_energy))
    log_.write(fmt::format("stage {} '{}' set the rate process: {}", k, stage.name,
                           laws::friction_log_line(system_.model)));
  const double wall = seconds_since(started);
  const long steps_timed = outcome.steps - (resume_from ? resume_from->step : 0);
  log_.write(stage_summary(k, stage, outcome, wall, steps_timed, system_.particles.size()));
  log_.write(met_at_once_warning(k, stage, outcome));
  log_.write(unreached_stop_warning(k, stage, outcome));
  if (const auto design = laws::design_overlap_ratio(system_.model)) {
    // The stiffness of these springs grows as the root of the overlap.
    const double largest = largest_overlap_ratio(system_);
    const double critical = critical_time_step(system_.particles, system_.max_stiffness());
    const double ratio = system_.time_step / critical * std::pow(std::max(largest / *design, 1.0), 0.25);
    log_.write(overlap_warning(k, stage, largest, *design, ratio));
  }
  if (stage.rate_time_scale != 1.0 || stage.acceleration.automatic)
    log_.write(accelerated_stage_summary(k, stage, outcome));
  log_.write(stage_time_breakdown(k, stage, phases_before, system_.pair_scratch.phase_seconds, wall));
}

bool ScenarioRun::run_stage_at(std::size_t k) {
  const StageSettings& stage = stages_[k];
  const StageProgress* resume_from = options_.resume && k == saved_.stage ? &saved_.within_stage : nullptr;
  io::RowContext row{static_cast<int>(k), resume_from ? resume_from->start_time : system_.time,
                     g_.real("output.reference_pressure"), 0.0, stage.rate_time_scale,
                     physical_time_before(reports_, reports_.size())};
  row.periodic = system_.periodic;
  std::optional<Measurement> previous = resume_from ? saved_.previous_row : std::nullopt;
  const Recorder recorder = recorder_for(row, previous);
  const CheckpointHook checkpoints = checkpoints_for(k, previous);
  const auto started = Clock::now();
  const std::vector<BlockPhaseSeconds> phases_before = system_.pair_scratch.phase_seconds;
  const laws::RateProcessInputs rate_before = laws::rate_inputs_of(system_.model.friction_values);
  const std::optional<StageOutcome> ran = run_guarded(stage, recorder, checkpoints, resume_from);
  if (!ran) {
    timeseries_->keep_partial();  // for the resumed run to go on with
    rates_->keep_partial();
    log_.write(fmt::format("stopped in stage {} '{}' at t = {:.6g} s, after {:.1f} s of wall time, with a checkpoint "
                           "in {}: go on with `creepdem run SCENARIO --out {} --resume`\n",
                           k, stage.name, system_.time, seconds_since(started_), checkpoint_path(folder_).string(),
                           folder_.string()));
    io::write_file_atomically(folder_ / "run.log", log_.text());
    return false;
  }
  const StageOutcome& outcome = *ran;
  timeseries_->flush();
  // A periodic cell also has the shear strain's rates, over the same windows.
  const bool sheared = system_.periodic && outcome.shear_rates.size() == outcome.rates.size();
  for (std::size_t w = 0; w < outcome.rates.size(); ++w) {
    const auto window_of = [&](const analysis::RateSample& r) {
      return RateWindow::of(r, stage.acceleration.automatic, stage.rate_time_scale);
    };
    const RateWindow shear = sheared ? window_of(outcome.shear_rates[w]) : RateWindow{};
    rates_->write(creep_rates_row(k, row.stage_start_time, window_of(outcome.rates[w]), sheared ? &shear : nullptr));
  }
  log_stage_end(k, stage, outcome, resume_from, rate_before, phases_before, started);
  reports_.push_back({stage.name, outcome});
  return true;
}

RunResult ScenarioRun::finish() {
  timeseries_->commit();
  rates_->commit();
  write_stage_table(folder_ / "stages.csv", scenario_, reports_, std::nullopt);
  if (g_.boolean("output.final_state"))
    io::write_sphere_file(folder_ / "final_state.csv", system_.particles, system_.walls.box);
  if (g_.boolean("output.final_contacts")) io::write_contact_file(folder_ / "final_contacts.csv", system_);
  io::write_file_atomically(folder_ / "run.log", log_.text());
  // Ended: a checkpoint left behind would only invite resuming a finished run.
  std::error_code ignored;
  std::filesystem::remove(checkpoint_path(folder_), ignored);
  return {reports_, true};
}

}  // namespace

RunResult run_scenario(const io::Scenario& scenario, const std::filesystem::path& output_directory, std::ostream& out,
                       const RunOptions& options) {
  ScenarioRun run(scenario, output_directory, out, options);
  run.open();
  for (std::size_t k = run.first_stage(); k < scenario.stages.size(); ++k)
    if (!run.run_stage_at(k)) return run.stopped();
  return run.finish();
}

}  // namespace creepdem
