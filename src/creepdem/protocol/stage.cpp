#include "creepdem/protocol/stage.hpp"

#include <algorithm>
#include <fmt/format.h>

#include <cmath>

#include "creepdem/io/schedule_file.hpp"
#include "creepdem/io/scenario.hpp"
#include "creepdem/protocol/health.hpp"

namespace creepdem {
namespace {

WallControl control_from(const std::string& name) {
  if (name == "stress") return WallControl::stress;
  if (name == "velocity") return WallControl::velocity;
  if (name == "stress_ratio") return WallControl::stress_ratio;
  if (name == "mean_stress") return WallControl::mean_stress;
  if (name == "constant_volume") return WallControl::constant_volume;
  return WallControl::fixed;
}

// Stop conditions are checked this often: cheap against the run, fine against any stage.
constexpr long check_every_steps = 100;

// The first stop condition the measurement meets, if any. All but the stress target read the
// walls' fields alone (measure_walls): checks between outputs measure nothing else.
std::optional<StageEnd> stop_reason(const Measurement& m, const StageSettings& stage,
                                    const analysis::LogTimeRate& rate, double time_in_stage) {
  if (stage.stop_at_target_stress && stress_target_reached(m, stage, time_in_stage)) return StageEnd::target_reached;
  if (stage.stop_axial_strain && (stage.stop_axial_strain_below ? m.axial_strain <= *stage.stop_axial_strain
                                                                   : m.axial_strain >= *stage.stop_axial_strain))
    return StageEnd::strain_reached;
  if (stage.stop_shear_strain && (*stage.stop_shear_strain < 0.0 ? m.shear_strain <= *stage.stop_shear_strain
                                                                 : m.shear_strain >= *stage.stop_shear_strain))
    return StageEnd::strain_reached;
  if (stage.stop_shear_stress && (*stage.stop_shear_stress < 0.0 ? m.shear_stress <= *stage.stop_shear_stress
                                                                 : m.shear_stress >= *stage.stop_shear_stress))
    return StageEnd::target_reached;
  if (stage.stop_deviator_stress && m.deviator_stress >= *stage.stop_deviator_stress) return StageEnd::deviator_reached;
  if (stage.stop_deviator_stress_below && m.deviator_stress <= *stage.stop_deviator_stress_below)
    return StageEnd::deviator_reached;
  if (stage.stop_at_creep_failure && rate.accelerating(stage.creep_failure_rate_ratio)) return StageEnd::creep_failure;
  return std::nullopt;
}

// The stage's stress schedule under `key`, or none.
std::shared_ptr<const StressSchedule> schedule_of(const io::ParameterSet& p, const char* key,
                                                  const std::filesystem::path& base_directory) {
  const std::string& file = p.text(key);
  if (file.empty()) return nullptr;
  try {
    return std::make_shared<const StressSchedule>(io::read_stress_schedule(base_directory / file));
  } catch (const std::runtime_error& e) {
    throw io::ScenarioError(fmt::format("stage '{}': key '{}' = \"{}\": {}", p.text("stage.name"), key, file, e.what()));
  }
}

}  // namespace

StageSettings StageSettings::from(const io::ParameterSet& p, const std::filesystem::path& base_directory) {
  StageSettings s;
  s.name = p.text("stage.name");
  const WallControl lateral_mode = control_from(p.text("stage.lateral_control"));
  AxisControl lateral{lateral_mode,
                      lateral_mode == WallControl::mean_stress ? p.real("stage.mean_stress") : p.real("stage.lateral_stress"),
                      p.real("stage.lateral_velocity"), p.real("stage.velocity_ramp_time"), p.real("stage.stress_ratio")};
  AxisControl axial{control_from(p.text("stage.axial_control")), p.real("stage.axial_stress"),
                    p.real("stage.axial_velocity"), p.real("stage.velocity_ramp_time")};
  axial.stress_rate = p.real("stage.axial_stress_rate");
  axial.stress_amplitude = p.real("stage.axial_stress_amplitude");
  axial.stress_period = p.real("stage.axial_stress_period");
  lateral.stress_rate = p.real("stage.lateral_stress_rate");
  axial.schedule = schedule_of(p, "stage.axial_stress_schedule", base_directory);
  lateral.schedule = schedule_of(p, "stage.lateral_stress_schedule", base_directory);
  s.controls = {lateral, lateral, axial};
  const std::string& shear = p.text("stage.shear_control");
  s.shear = {shear == "rate" ? ShearControl::rate : shear == "stress" ? ShearControl::stress : ShearControl::fixed,
             p.real("stage.shear_rate"), p.real("stage.velocity_ramp_time"), p.real("stage.shear_stress")};
  s.hold_shear_stress = p.boolean("stage.hold_shear_stress");
  s.stop_shear_strain = p.optional_real("stage.stop_shear_strain");
  s.stop_shear_stress = p.optional_real("stage.stop_shear_stress");
  s.creep_in_shear = p.text("stage.creep_strain") == "shear";
  s.hold_axial_stress = p.boolean("stage.hold_axial_stress");
  s.hold_lateral_stress = p.boolean("stage.hold_lateral_stress");
  s.max_duration = p.real("stage.max_duration");
  s.stop_at_target_stress = p.boolean("stage.stop_at_target_stress");
  s.stress_tolerance = p.real("stage.stress_tolerance");
  s.unbalanced_force_tolerance = p.real("stage.unbalanced_force_tolerance");
  s.stop_axial_strain = p.optional_real("stage.stop_axial_strain");
  s.stop_deviator_stress = p.optional_real("stage.stop_deviator_stress");
  if (p.has("stage.stop_mobilisation"))
    s.stop_deviator_stress = p.real("stage.stop_mobilisation") * p.real("stage.peak_deviator_stress");
  s.stop_deviator_stress_below = p.optional_real("stage.stop_deviator_stress_below");
  s.stop_at_creep_failure = p.boolean("stage.stop_at_creep_failure");
  s.creep_failure_rate_ratio = p.real("stage.creep_failure_rate_ratio");
  s.rate_first_window = p.real("stage.rate_first_window");
  s.rate_windows_per_decade = p.real("stage.rate_windows_per_decade");
  s.rate_max_window = p.real("stage.rate_max_window");
  s.zero_strain = p.boolean("stage.zero_strain");
  s.temperature = p.optional_real("stage.temperature");
  s.activation_energy = p.optional_real("stage.activation_energy");
  s.rate_time_scale = p.real("stage.rate_time_scale");
  s.acceleration = {p.boolean("stage.auto_acceleration"), p.real("stage.max_inertial_number"),
                    p.real("stage.scale_growth_time"), p.real("stage.max_rate_time_scale"),
                    p.real("stage.scale_start_time")};
  s.max_physical_duration = p.optional_real("stage.max_physical_duration");
  s.reset_friction_state = p.boolean("stage.reset_friction_state");
  return s;
}

const char* to_string(StageEnd end) {
  switch (end) {
    case StageEnd::target_reached: return "target_reached";
    case StageEnd::strain_reached: return "strain_reached";
    case StageEnd::deviator_reached: return "deviator_reached";
    case StageEnd::creep_failure: return "creep_failure";
    case StageEnd::duration_elapsed: return "duration_elapsed";
  }
  return "?";
}

bool stress_target_reached(const Measurement& m, const StageSettings& stage, double time_in_stage) {
  for (int axis = 0; axis < 3; ++axis) {
    const AxisControl& c = stage.controls[axis];
    if (!stress_controlled(c)) continue;
    const double target = target_stress_of(c, m.wall_stress.z, time_in_stage);
    // Relative error, with 1 Pa as the floor so a zero target stays meaningful; NaN is never near.
    const double scale = std::max(std::abs(target), 1.0);
    if (!(std::abs(m.wall_stress[axis] - target) <= stage.stress_tolerance * scale)) return false;
  }
  return m.unbalanced_force_ratio <= stage.unbalanced_force_tolerance;
}

void run_controlled_steps(System& system, const std::array<AxisControl, 3>& controls, const ServoSettings& servo,
                          long steps, double start_time, const CellShearControl& shear) {
  for (long k = 0; k < steps; ++k) {
    apply_wall_controls(system.walls, controls, servo, system.time_step, system.time - start_time);
    if (system.periodic)
      system.tilt_velocity = tilt_velocity_of(shear, system.shear_stress(), system.shear_stiffness(),
                                              system.walls.box.length(2), servo, system.time_step,
                                              system.time - start_time);
    // The servo reads the walls only: between these steps nothing looks at the spheres.
    k + 1 < steps ? system.step_opening_next() : system.step();
  }
}

namespace {

// d_mean sqrt(rho) of the sample, for the inertial number I = rate d sqrt(rho / p).
double inertial_length(const Particles& particles) {
  double radii = 0.0, mass = 0.0;
  for (std::size_t i = 0; i < particles.size(); ++i) {
    radii += particles.radius[i];
    mass += particles.mass[i];
  }
  const double solid = particles.solid_volume();
  if (particles.size() == 0 || !(solid > 0.0)) return 0.0;
  return 2.0 * radii / static_cast<double>(particles.size()) * std::sqrt(mass / solid);
}

// A stage's creep acceleration on the contacts while it runs, and none once it ends, however it
// ends (finished, stopped at a checkpoint, or by an error): later stages see eq. (1).
class StageAcceleration {
 public:
  explicit StageAcceleration(System& system) : system_(system) {}
  StageAcceleration(const StageAcceleration&) = delete;
  StageAcceleration& operator=(const StageAcceleration&) = delete;
  ~StageAcceleration() { system_.rate_time_scale = 1.0; }
  void set(double scale) { system_.rate_time_scale = scale; }

 private:
  System& system_;
};

// Every contact counts as not yet slid (stage.reset_friction_state).
void reset_friction_state(System& system) {
  for (ContactState& c : system.neighbours.state()) {
    c.accumulated_slip = 0.0;
    c.sliding_speed = 0.0;
  }
}

}  // namespace

std::optional<StageOutcome> run_stage(System& system, const StageSettings& requested, const ServoSettings& servo,
                                      StrainReference& reference, const Recorder& recorder, io::Progress& progress,
                                      const CheckpointHook& checkpoints, const StageProgress* resume) {
  const auto take_measurement = [&] { return measure(system, reference, recorder.settings); };
  StageOutcome outcome;
  StageSettings stage = requested;
  const bool automatic = stage.acceleration.automatic;
  // An automatic stage counts its rate windows in physical time.
  analysis::LogTimeRate rate(stage.rate_first_window, stage.rate_windows_per_decade, stage.rate_max_window);
  analysis::LogTimeRate shear_rate = rate;  // the same windows, fed the shear strain (a periodic cell)
  const bool sheared = system.periodic;
  const analysis::LogTimeRate& creep_rate = stage.creep_in_shear ? shear_rate : rate;
  const auto creep_strain = [&](const Measurement& m) { return stage.creep_in_shear ? m.shear_strain : m.axial_strain; };
  AutoAcceleration acceleration(stage.acceleration, inertial_length(system.particles), stage.rate_time_scale);
  double start_time = system.time;
  double physical_time = 0.0;  // in the stage, where automatic (constant scales: S x simulated)
  long step = 0;
  if (resume) {
    outcome.first = resume->first;
    outcome.steps = step = resume->step;
    start_time = resume->start_time;
    physical_time = resume->physical_time;
    for (int axis = 0; axis < 3; ++axis) stage.controls[axis].target_stress = resume->target_stress[axis];
    if (stage.hold_shear_stress) stage.shear.target_stress = resume->first.shear_stress;
    rate.restore(resume->rate);
    shear_rate.restore(resume->shear_rate);
    acceleration.restore(resume->acceleration);
    progress.start_stage(stage.name, stage.max_duration, stage.max_physical_duration);
  } else {
    if (requested.zero_strain) reference = StrainReference::of(system.walls.box, system.tilt);
    if (requested.temperature) system.model.friction_values.set(laws::temperature_key, *requested.temperature);
    if (requested.activation_energy)
      system.model.friction_values.set(laws::activation_energy_key, *requested.activation_energy);
    if (requested.reset_friction_state) reset_friction_state(system);
    outcome.first = take_measurement();
    // Holding the stresses of the start: the targets are what the walls carry now.
    if (stage.hold_lateral_stress) stage.controls[0].target_stress = outcome.first.wall_stress.x;
    if (stage.hold_lateral_stress) stage.controls[1].target_stress = outcome.first.wall_stress.y;
    if (stage.hold_axial_stress) stage.controls[2].target_stress = outcome.first.wall_stress.z;
    if (stage.hold_shear_stress) stage.shear.target_stress = outcome.first.shear_stress;
    rate.add(0.0, outcome.first.axial_strain, 0.0);
    if (sheared) shear_rate.add(0.0, outcome.first.shear_strain, 0.0);
    acceleration.check(0.0, creep_strain(outcome.first), outcome.first.mean_stress, 0.0);
    progress.start_stage(stage.name, stage.max_duration, stage.max_physical_duration);
  }
  // A negative strain limit is one of extension, reached from above.
  stage.stop_axial_strain_below = stage.stop_axial_strain && *stage.stop_axial_strain < 0.0;
  StageAcceleration contacts_accelerated(system);  // for this stage alone, resumed or not
  contacts_accelerated.set(acceleration.scale());
  const auto physical_now = [&] {
    return automatic ? physical_time : stage.rate_time_scale * (system.time - start_time);
  };
  const auto clock_now = [&] { return StageClock{physical_now(), acceleration.scale(), acceleration.inertial_number()}; };
  if (!resume) {
    recorder.sink(outcome.first, clock_now());
    if (recorder.snapshot_every_steps > 0) recorder.snapshot();
  }
  const auto progress_now = [&] {
    return StageProgress{step,
                         start_time,
                         {stage.controls[0].target_stress, stage.controls[1].target_stress, stage.controls[2].target_stress},
                         outcome.first,
                         rate.state(),
                         shear_rate.state(),
                         physical_time,
                         acceleration.state()};
  };
  // A stage ends at the step boundary that first reaches its duration (small slack for round-off).
  const auto steps_for_duration = static_cast<long>(std::ceil(stage.max_duration / system.time_step - 1e-9));
  const double physical_limit = stage.max_physical_duration.value_or(INFINITY);
  bool stopped = false;
  const auto next_multiple = [](long at, long every) { return (at / every + 1) * every; };
  long last_checkpoint = step;
  double simulated_since_check = 0.0;
  const bool snapshots = recorder.snapshot_every_steps > 0;
  while (step < steps_for_duration && !stopped) {
    // Up to the next step whose end is looked at, the steps run without a look in between.
    const long next_snapshot = snapshots ? next_multiple(step, recorder.snapshot_every_steps) : steps_for_duration;
    const long next_check = next_multiple(step, check_every_steps);
    const long next_looked_at =
        std::min({next_multiple(step, recorder.every_steps), next_check, next_snapshot, steps_for_duration});
    const double span = static_cast<double>(next_looked_at - step) * system.time_step;
    if (automatic) {
      // The scale stays as it is up to the next check; the last steps land on the physical duration.
      if (std::isfinite(physical_limit))
        acceleration.cap_for(physical_limit - physical_time,
                             static_cast<double>(next_check - step) * system.time_step);
      contacts_accelerated.set(acceleration.scale());
    }
    run_controlled_steps(system, stage.controls, servo, next_looked_at - step, start_time, stage.shear);
    step = next_looked_at;
    outcome.steps = step;
    physical_time += acceleration.scale() * span;
    simulated_since_check += span;
    const bool output_due = step % recorder.every_steps == 0;
    const bool check_due = step % check_every_steps == 0;
    // Before the checkpoint below, which counts it.
    if (snapshots && step % recorder.snapshot_every_steps == 0) recorder.snapshot();
    if (!output_due && !check_due) continue;
    // A check that writes nothing reads the walls alone, unless the stop asks for the spheres'
    // balance too (the stress target); a stop found so is then measured in full, for its row.
    const bool walls_alone = !output_due && !stage.stop_at_target_stress;
    Measurement m = walls_alone ? measure_walls(system, reference) : take_measurement();
    const StageClock clock = clock_now();  // the scale the steps just ran at
    if (const auto fault = physics_fault(system, m))
      throw PhysicsError(fmt::format("stage '{}', step {} of the stage (t = {:.9g} s): {}. The outputs end at the "
                                     "last sound row, within {} steps of the fault; a checkpoint, if one was written, "
                                     "holds an earlier state",
                                     stage.name, step, system.time, *fault, check_every_steps));
    if (check_due) {
      const double stage_time = automatic ? physical_time : system.time - start_time;
      rate.add(stage_time, m.axial_strain, system.time - start_time);
      if (sheared) shear_rate.add(stage_time, m.shear_strain, system.time - start_time);
      acceleration.check(simulated_since_check, creep_strain(m), m.mean_stress, physical_time);
      simulated_since_check = 0.0;
      progress.update(system.time - start_time, step, physical_now(), acceleration.scale());
      if (const auto reason = stop_reason(m, stage, creep_rate, system.time - start_time)) {
        outcome.end = *reason;
        stopped = true;
      } else if (physical_now() >= physical_limit * (1.0 - 1e-12)) {
        outcome.end = StageEnd::duration_elapsed;
        stopped = true;
      }
      if (stopped) {
        if (walls_alone) m = take_measurement();
        outcome.last = m;  // without a stop, the stage's end is measured after the loop
      }
    }
    if (output_due || stopped) recorder.sink(m, clock);
    // Saved after the row it wrote, and only where the stage goes on: a resumed stage starts
    // with its next step.
    const bool steps_due = checkpoints.every_steps > 0 &&
                           step / checkpoints.every_steps > last_checkpoint / checkpoints.every_steps;
    const bool checkpoint_due = check_due && !stopped && step < steps_for_duration &&
                                (steps_due || (checkpoints.due_by_time && checkpoints.due_by_time()));
    if (checkpoint_due) {
      last_checkpoint = step;
      if (!checkpoints.save(progress_now())) {
        progress.finish_stage();
        return std::nullopt;
      }
    }
  }
  if (!stopped) {
    outcome.last = take_measurement();
    if (outcome.steps % recorder.every_steps != 0) recorder.sink(outcome.last, clock_now());
  }
  if (snapshots && outcome.steps % recorder.snapshot_every_steps != 0) recorder.snapshot();
  outcome.duration = system.time - start_time;
  outcome.physical_duration = physical_now();
  outcome.final_rate_time_scale = acceleration.scale();
  outcome.rates = rate.samples();
  outcome.shear_rates = shear_rate.samples();
  outcome.creep_in_shear = stage.creep_in_shear;
  progress.finish_stage();
  return outcome;
}

StageOutcome run_stage(System& system, const StageSettings& stage, const ServoSettings& servo,
                       StrainReference& reference, const Recorder& recorder, io::Progress& progress) {
  return *run_stage(system, stage, servo, reference, recorder, progress, CheckpointHook{});
}

}  // namespace creepdem
