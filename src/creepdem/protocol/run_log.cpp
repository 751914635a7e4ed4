#include "creepdem/protocol/run_log.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <ostream>

#include "creepdem/contact/forces.hpp"

namespace creepdem {

void RunLog::write(const std::string& text) {
  out_ << text << std::flush;
  kept_ += text;
}

std::string stage_summary(std::size_t k, const StageSettings& stage, const StageOutcome& outcome, double wall_seconds,
                          long steps_timed, std::size_t spheres) {
  const Measurement& m = outcome.last;
  return fmt::format(
      "stage {} '{}': {} after {:.6g} s ({} steps, {:.1f} s wall, {:.3g} particle-steps/s); "
      "sigma = ({:.6g}, {:.6g}, {:.6g}) Pa, p = {:.6g} Pa, q = {:.6g} Pa, e1 = {:.5g}, ev = {:.5g}, "
      "porosity {:.4f}, Z = {:.3f}\n",
      k, stage.name, to_string(outcome.end), outcome.duration, outcome.steps, wall_seconds,
      static_cast<double>(steps_timed) * static_cast<double>(spheres) / std::max(wall_seconds, 1e-9), m.wall_stress.x,
      m.wall_stress.y, m.wall_stress.z, m.mean_stress, m.deviator_stress, m.axial_strain, m.volumetric_strain,
      m.porosity, m.coordination_number);
}

std::string stage_time_breakdown(std::size_t k, const StageSettings& stage, const std::vector<BlockPhaseSeconds>& before,
                                 const std::vector<BlockPhaseSeconds>& after, double wall_seconds) {
  const std::vector<BlockPhaseSeconds> spent = phase_seconds_since(before, after);
  double busiest = 0.0;
  for (const BlockPhaseSeconds& t : spent) busiest = std::max(busiest, t.pair_loop + t.finishing);
  if (!(busiest > 0.0) || !(wall_seconds > 0.0)) return {};
  const auto percent = [&](double BlockPhaseSeconds::*phase) {
    std::string shares;
    for (std::size_t b = 0; b < spent.size(); ++b)
      shares += fmt::format("{}{:.0f}%", b == 0 ? "" : " / ", 100.0 * (spent[b].*phase) / wall_seconds);
    return shares;
  };
  return fmt::format("stage {} '{}' time{}: pair loop {} (cross pairs {}), finishing {}; outside them {:.0f}% of {:.1f} s\n",
                     k, stage.name, spent.size() > 1 ? fmt::format(" by thread (0-{})", spent.size() - 1) : "",
                     percent(&BlockPhaseSeconds::pair_loop), percent(&BlockPhaseSeconds::cross_pairs),
                     percent(&BlockPhaseSeconds::finishing),
                     100.0 * std::max(0.0, 1.0 - busiest / wall_seconds), wall_seconds);
}

std::string accelerated_stage_summary(std::size_t k, const StageSettings& stage, const StageOutcome& outcome) {
  if (stage.acceleration.automatic)
    return fmt::format("stage {} '{}': accelerated automatically (stage.auto_acceleration), {:.6g} times at the end: "
                       "{:.6g} s of physical time\n",
                       k, stage.name, outcome.final_rate_time_scale, outcome.physical_duration);
  return fmt::format("stage {} '{}': accelerated {:.6g} times (stage.rate_time_scale): {:.6g} s of physical time\n", k,
                     stage.name, stage.rate_time_scale, outcome.physical_duration);
}

std::string met_at_once_warning(std::size_t k, const StageSettings& stage, const StageOutcome& outcome) {
  const Measurement& first = outcome.first;
  const bool extension = stage.stop_axial_strain && *stage.stop_axial_strain < 0.0;
  if (outcome.end == StageEnd::strain_reached && stage.stop_axial_strain &&
      (extension ? first.axial_strain <= *stage.stop_axial_strain : first.axial_strain >= *stage.stop_axial_strain))
    return fmt::format("warning: stage {} '{}' ended at once: stage.stop_axial_strain = {} was already passed at its "
                       "start (axial strain {:.6g}; strains count from the run's start unless stage.zero_strain)\n",
                       k, stage.name, *stage.stop_axial_strain, first.axial_strain);
  if (outcome.end == StageEnd::deviator_reached && stage.stop_deviator_stress &&
      first.deviator_stress >= *stage.stop_deviator_stress)
    return fmt::format("warning: stage {} '{}' ended at once: its deviator stress limit {:.6g} Pa was already "
                       "passed at its start (q = {:.6g} Pa)\n",
                       k, stage.name, *stage.stop_deviator_stress, first.deviator_stress);
  return "";
}

std::string unreached_stop_warning(std::size_t k, const StageSettings& stage, const StageOutcome& outcome) {
  if (outcome.end != StageEnd::duration_elapsed) return "";
  const Measurement& last = outcome.last;
  if (stage.stop_deviator_stress)
    return fmt::format("warning: stage {} '{}' ran its whole duration ({:.6g} s) without q reaching its limit {:.6g} Pa "
                       "(stage.stop_deviator_stress or stop_mobilisation x peak_deviator_stress): it ended at q = "
                       "{:.6g} Pa, e1 = {:.5g}; a stage after it that holds the stress starts there, not at the level "
                       "asked for (a sample weaker than the one the peak came from, or a duration too short)\n",
                       k, stage.name, outcome.duration, *stage.stop_deviator_stress, last.deviator_stress,
                       last.axial_strain);
  if (stage.stop_axial_strain)
    return fmt::format("warning: stage {} '{}' ran its whole duration ({:.6g} s) without the axial strain reaching "
                       "stage.stop_axial_strain = {}: it ended at e1 = {:.5g}\n",
                       k, stage.name, outcome.duration, *stage.stop_axial_strain, last.axial_strain);
  return "";
}

std::string overlap_warning(std::size_t k, const StageSettings& stage, double largest_overlap_ratio,
                            double design_overlap_ratio, double time_step_ratio) {
  if (!(largest_overlap_ratio > design_overlap_ratio)) return "";
  return fmt::format("warning: stage {} '{}' ended with contacts overlapping up to {:.3g} of R*, above "
                     "contact.design_overlap_ratio = {} that the time step was chosen for: the stiffest contact's "
                     "time step is {:.3g} x sqrt(m_min/k) (set up for integration.time_step_safety); raise "
                     "contact.design_overlap_ratio to {:.2g} or more\n",
                     k, stage.name, largest_overlap_ratio, design_overlap_ratio, time_step_ratio,
                     largest_overlap_ratio);
}

}  // namespace creepdem
