#pragma once
// A stage of a laboratory test: a wall control per axis held until a stop condition.
#include <filesystem>
#include <functional>
#include <optional>
#include <stdexcept>
#include <string>

#include "creepdem/analysis/creep_rate.hpp"
#include "creepdem/io/parameters.hpp"
#include "creepdem/io/progress.hpp"
#include "creepdem/measure/measurements.hpp"
#include "creepdem/protocol/acceleration.hpp"
#include "creepdem/walls/servo.hpp"

namespace creepdem {

// A stage's clocks at a measurement: physical time, and the acceleration that relates it to
// the simulated time the measurement holds.
struct StageClock {
  double physical_time = 0.0;    // s since the stage began (simulated time x the scale so far)
  double rate_time_scale = 1.0;  // S over the steps just run
  double inertial_number = 0.0;  // the acceleration's guard at the last check (AutoAcceleration)
};

using MeasurementSink = std::function<void(const Measurement&, const StageClock&)>;

struct StageSettings {
  std::string name = "stage";
  std::array<AxisControl, 3> controls{};  // x, y, z
  bool hold_axial_stress = false;         // stress targets from the state at the start
  bool hold_lateral_stress = false;
  CellShearControl shear;                 // a periodic cell's tilt (simple shear)
  bool hold_shear_stress = false;         // its target from the shear stress at the start
  std::optional<double> stop_shear_strain;
  std::optional<double> stop_shear_stress;  // Pa
  bool creep_in_shear = false;            // creep read from gamma: the stop, the acceleration, m
  double max_duration = 1.0;              // s
  bool stop_at_target_stress = false;
  double stress_tolerance = 0.005;
  double unbalanced_force_tolerance = 1e-3;
  std::optional<double> stop_axial_strain;
  bool stop_axial_strain_below = false;  // set at the start: a negative limit, reached by extension
  std::optional<double> stop_deviator_stress;        // Pa, q rising to it
  std::optional<double> stop_deviator_stress_below;  // Pa, q falling to it
  bool stop_at_creep_failure = false;
  double creep_failure_rate_ratio = 10.0;
  double rate_first_window = 1e-4;  // s
  double rate_windows_per_decade = 10.0;
  double rate_max_window = 0.02;  // s of simulated time
  bool zero_strain = false;
  std::optional<double> temperature;        // K, set from this stage on
  std::optional<double> activation_energy;  // J/mol, set from this stage on
  double rate_time_scale = 1.0;             // this stage's creep acceleration (ContactModel), or where
                                            // automatic, the scale it starts at
  AccelerationSettings acceleration;
  std::optional<double> max_physical_duration;  // s
  bool reset_friction_state = false;        // every contact counts as not yet slid at the start

  // stop_mobilisation * peak_deviator_stress becomes stop_deviator_stress.
  // `base_directory`: where a stress schedule's relative file name resolves (the scenario's);
  // throws io::ScenarioError naming the stage and key of an unreadable schedule.
  static StageSettings from(const io::ParameterSet& stage, const std::filesystem::path& base_directory = ".");
};

// Where and how often a stage reports its measurements.
struct Recorder {
  long every_steps = 1000;
  MeasureSettings settings;
  MeasurementSink sink = [](const Measurement&, const StageClock&) {};
  // Called every `snapshot_every_steps` steps of a stage (0: never), at its start and at its
  // end, with the system ready to be read (ParaView snapshots).
  long snapshot_every_steps = 0;
  std::function<void()> snapshot = [] {};
};

// The physics went wrong (protocol/health.hpp): the stage stops at the check that sees it,
// before any checkpoint could save that state.
class PhysicsError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

enum class StageEnd { target_reached, strain_reached, deviator_reached, creep_failure, duration_elapsed };
const char* to_string(StageEnd end);

struct StageOutcome {
  StageEnd end = StageEnd::duration_elapsed;
  Measurement first, last;
  long steps = 0;
  double duration = 0.0;                       // s
  double physical_duration = 0.0;              // s: duration x the scale, summed over the stage
  double final_rate_time_scale = 1.0;          // S at the end
  std::vector<analysis::RateSample> rates;     // log-time axial strain rate over the stage
  // In a periodic cell, the shear strain's over the same windows (empty with walls).
  std::vector<analysis::RateSample> shear_rates;
  bool creep_in_shear = false;                 // the stage read its creep from the shear strain

  // The rates the stage's creep was read from (stage.creep_strain).
  const std::vector<analysis::RateSample>& creep_rates() const { return creep_in_shear ? shear_rates : rates; }
};

// True when every stress-controlled axis is within tolerance of its target at `time_in_stage`
// (s) and the sample is at rest.
bool stress_target_reached(const Measurement& m, const StageSettings& stage, double time_in_stage = 0.0);

// `steps` steps under fixed wall controls, the servo acting before each step, nothing measured
// or recorded (`start_time`: the time the controls' ramps count from). All but the last open
// the next step (System::step_opening_next); the last ends as a plain step, ready to be read.
void run_controlled_steps(System& system, const std::array<AxisControl, 3>& controls, const ServoSettings& servo,
                          long steps, double start_time, const CellShearControl& shear = {});

// Where a stage stands at one of its checks: with the system's state, enough to go on from
// there as if it had never stopped (checkpoints).
struct StageProgress {
  long step = 0;                          // steps taken in the stage
  double start_time = 0.0;                // s, the system's time when the stage began
  std::array<double, 3> target_stress{};  // Pa, per axis, as the stage began (held stresses fixed then)
  Measurement first;                      // the stage's first measurement
  analysis::LogTimeRate::State rate;      // its windowed axial strain rate so far
  analysis::LogTimeRate::State shear_rate;  // and shear strain rate (a periodic cell)
  double physical_time = 0.0;             // s since the stage began
  AutoAcceleration::State acceleration;   // the scale and its guard
};

// At the first check on or after every `every_steps` steps of a stage (0: never), or at a
// check where `due_by_time` says so (a wall-clock interval, if set), the stage hands its
// progress to `save`, which returns false to end the run there (resumed later). When the
// checkpoints fall changes no result.
struct CheckpointHook {
  long every_steps = 0;
  std::function<bool()> due_by_time;
  std::function<bool(const StageProgress&)> save;
};

// Runs one stage, handing a measurement to the recorder's sink every every_steps and at both
// ends. `reference` is reset at the start when the stage asks for zero_strain; temperature
// and activation energy, when the stage sets them, stay set for the stages after it. With
// `resume`, the stage goes on from that progress (the system, `reference` and the recorder's
// rows restored by the caller) and begins nothing anew. Returns no outcome where the hook's
// save ended the run.
std::optional<StageOutcome> run_stage(System& system, const StageSettings& stage, const ServoSettings& servo,
                                      StrainReference& reference, const Recorder& recorder, io::Progress& progress,
                                      const CheckpointHook& checkpoints, const StageProgress* resume = nullptr);

// The same without checkpoints: always returns the stage's outcome.
StageOutcome run_stage(System& system, const StageSettings& stage, const ServoSettings& servo,
                       StrainReference& reference, const Recorder& recorder, io::Progress& progress);

}  // namespace creepdem
