#include "creepdem/protocol/stage.hpp"

#include <cmath>

namespace creepdem {
namespace {

WallControl control_from(const std::string& name) {
  if (name == "stress") return WallControl::stress;
  if (name == "velocity") return WallControl::velocity;
  return WallControl::fixed;
}

// Stop conditions are checked this often: cheap against the run, fine against any stage.
constexpr long check_every_steps = 100;

}  // namespace

StageSettings StageSettings::from(const io::ParameterSet& p) {
  StageSettings s;
  s.name = p.text("stage.name");
  AxisControl lateral{control_from(p.text("stage.lateral_control")), p.real("stage.lateral_stress"),
                      p.real("stage.lateral_velocity"), p.real("stage.velocity_ramp_time")};
  AxisControl axial{control_from(p.text("stage.axial_control")), p.real("stage.axial_stress"),
                    p.real("stage.axial_velocity"), p.real("stage.velocity_ramp_time")};
  s.controls = {lateral, lateral, axial};
  s.max_duration = p.real("stage.max_duration");
  s.stop_at_target_stress = p.boolean("stage.stop_at_target_stress");
  s.stress_tolerance = p.real("stage.stress_tolerance");
  s.unbalanced_force_tolerance = p.real("stage.unbalanced_force_tolerance");
  s.stop_axial_strain = p.optional_real("stage.stop_axial_strain");
  s.zero_strain = p.boolean("stage.zero_strain");
  s.temperature = p.optional_real("stage.temperature");
  s.activation_energy = p.optional_real("stage.activation_energy");
  return s;
}

const char* to_string(StageEnd end) {
  switch (end) {
    case StageEnd::target_reached: return "target_reached";
    case StageEnd::strain_reached: return "strain_reached";
    case StageEnd::duration_elapsed: return "duration_elapsed";
  }
  return "?";
}

bool stress_target_reached(const Measurement& m, const StageSettings& stage) {
  for (int axis = 0; axis < 3; ++axis) {
    const AxisControl& c = stage.controls[axis];
    if (c.mode != WallControl::stress) continue;
    // Relative error, with 1 Pa as the floor so a zero target stays meaningful.
    const double scale = std::max(std::abs(c.target_stress), 1.0);
    if (std::abs(m.wall_stress[axis] - c.target_stress) > stage.stress_tolerance * scale) return false;
  }
  return m.unbalanced_force_ratio <= stage.unbalanced_force_tolerance;
}

StageOutcome run_stage(System& system, const StageSettings& stage, const ServoSettings& servo,
                       StrainReference& reference, const Recorder& recorder, io::Progress& progress) {
  if (stage.zero_strain) reference = StrainReference::of(system.walls.box);
  if (stage.temperature) system.model.rate_inputs.temperature = *stage.temperature;
  if (stage.activation_energy) system.model.rate_inputs.activation_energy = *stage.activation_energy;
  const long output_every = recorder.every_steps;
  const auto& sink = recorder.sink;
  const auto take_measurement = [&] { return measure(system, reference, recorder.settings); };
  const double start_time = system.time;
  StageOutcome outcome;
  progress.start_stage(stage.name, stage.max_duration);
  sink(take_measurement());
  // A stage ends at the step boundary that first reaches its duration (small slack for round-off).
  const auto steps_for_duration = static_cast<long>(std::ceil(stage.max_duration / system.time_step - 1e-9));
  for (long step = 1; step <= steps_for_duration; ++step) {
    apply_wall_controls(system.walls, stage.controls, servo, system.time_step, system.time - start_time);
    system.step();
    const bool output_due = step % output_every == 0;
    const bool check_due = step % check_every_steps == 0;
    if (output_due || check_due) {
      const Measurement m = take_measurement();
      if (output_due) sink(m);
      if (check_due) {
        progress.update(system.time - start_time, step);
        bool stop = false;
        if (stage.stop_at_target_stress && stress_target_reached(m, stage)) {
          outcome.end = StageEnd::target_reached;
          stop = true;
        } else if (stage.stop_axial_strain && m.axial_strain >= *stage.stop_axial_strain) {
          outcome.end = StageEnd::strain_reached;
          stop = true;
        }
        if (stop) {
          outcome.steps = step;
          if (!output_due) sink(m);
          outcome.last = m;
          break;
        }
      }
    }
    outcome.steps = step;
  }
  if (outcome.end == StageEnd::duration_elapsed) {
    outcome.last = take_measurement();
    if (outcome.steps % output_every != 0) sink(outcome.last);
  }
  outcome.duration = system.time - start_time;
  progress.finish_stage();
  return outcome;
}

}  // namespace creepdem
