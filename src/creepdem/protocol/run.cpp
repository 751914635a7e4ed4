#include "creepdem/protocol/run.hpp"

#include <fmt/format.h>
#include <fmt/ostream.h>

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <optional>
#include <ostream>
#include <sstream>
#include <vector>

#include "creepdem/geometry/sphere_pair.hpp"
#include "creepdem/integrate/integrator.hpp"
#include "creepdem/io/atomic_file.hpp"
#include "creepdem/io/contact_file.hpp"
#include "creepdem/io/folder_lock.hpp"
#include "creepdem/io/paraview.hpp"
#include "creepdem/io/sphere_file.hpp"
#include "creepdem/io/timeseries.hpp"
#include "creepdem/particles/spatial_order.hpp"
#include "creepdem/protocol/sample_generation.hpp"

namespace creepdem {

laws::ContactModel contact_model_from(const io::ParameterSet& g) {
  laws::ContactModel model;
  model.normal = {g.real("contact.normal_stiffness")};
  model.tangential = {g.real("contact.tangential_stiffness")};
  model.friction = *laws::find_law(laws::friction_laws, g.text("contact.friction_law"));
  model.coulomb = {g.real("contact.friction_coefficient")};
  model.rate_inputs = {g.real("contact.temperature"), g.real("contact.flow_unit"), g.real("contact.bonds_per_newton"),
                       g.real("contact.activation_energy")};
  model.initial_friction_coefficient = g.real("contact.initial_friction_coefficient");
  model.wall_normal = {g.optional_real("contact.wall_normal_stiffness").value_or(model.normal.stiffness)};
  model.wall_friction = {g.real("contact.wall_friction_coefficient")};
  return model;
}

namespace {

constexpr const char* snapshot_folder = "paraview";  // in the run folder

void log_contact_model(const laws::ContactModel& model, std::ostream& log) {
  const auto& in = model.rate_inputs;
  const laws::RateProcess rate = model.rate_process();
  fmt::print(log,
             "rate process: T = {} K, lambda = {} m, n1 = {} /N, dF = {} J/mol -> A = {:.4g} m/s, B = {:.5g} "
             "(1/B = {:.4g}), v0 = lambda kT/h = {:.4g} m/s\n",
             in.temperature, in.flow_unit, in.bonds_per_newton, in.activation_energy, rate.rate_prefactor,
             rate.friction_scale, 1.0 / rate.friction_scale,
             in.flow_unit * constants::boltzmann * in.temperature / constants::planck);
}

GenerationSettings generation_from(const io::ParameterSet& g) {
  GenerationSettings s;
  s.box = {{0, 0, 0}, {g.real("sample.length_x"), g.real("sample.length_y"), g.real("sample.length_z")}};
  s.diameter_min = g.real("sample.diameter_min");
  s.diameter_max = g.real("sample.diameter_max");
  s.density = g.real("sample.density");
  s.porosity = g.real("sample.porosity");
  s.seed = static_cast<std::uint64_t>(g.integer("sample.seed"));
  s.initial_radius_ratio = g.real("sample.initial_radius_ratio");
  s.growth_steps = g.integer("sample.growth_steps");
  s.settle_steps = g.integer("sample.settle_steps");
  s.growth_friction_coefficient = g.real("sample.growth_friction_coefficient");
  return s;
}

// Above this fraction of sqrt(m_min/k_max) the small packing's isotropic compression never
// comes to rest (at 0.7 and 1.0; at 0.5 it does): worth a warning.
constexpr double noisy_time_step_ratio = 0.5;

// Explicit integration of a sphere held by several contacts is unstable beyond about
// sqrt(m_min/k_max) (a lone pair: sqrt(2) of it): above it nothing runs.
void set_time_step_and_skin(System& system, const io::ParameterSet& g, double smallest_diameter) {
  if (system.particles.size() == 0)
    throw io::ScenarioError("the sample has no spheres: the box is too small for the smallest sphere (or the "
                            "sphere file is empty); enlarge sample.length_x/y/z or lower sample.diameter_min/max");
  const double critical = critical_time_step(system.particles, system.max_stiffness());
  system.time_step = g.optional_real("integration.time_step").value_or(g.real("integration.time_step_safety") * critical);
  if (system.time_step > critical)
    throw io::ScenarioError(fmt::format(
        "integration.time_step = {:.4g} s is {:.3g} x sqrt(m_min/k_max) = {:.4g} s, above which the integration is "
        "unstable; set it to at most {:.4g} s (0.2 x, the default of integration.time_step_safety) or leave it out",
        system.time_step, system.time_step / critical, critical, 0.2 * critical));
  system.neighbours.set_skin(g.optional_real("integration.neighbour_skin").value_or(0.1 * smallest_diameter));
}

// A run holds about 750 bytes a sphere (docs/performance.md); 1 KiB leaves room for the
// outputs' buffers. A sample that cannot fit in this machine's memory is refused before any
// of it is allocated.
constexpr double bytes_per_sphere = 1024.0;

void check_memory_for(double spheres) {
  const double memory = static_cast<double>(sysconf(_SC_PHYS_PAGES)) * static_cast<double>(sysconf(_SC_PAGE_SIZE));
  const double needed = spheres * bytes_per_sphere;
  // Sphere indices are 32-bit in the neighbour lists, whatever the memory.
  if (!(needed <= memory) || !(spheres < 4e9))
    throw io::ScenarioError(fmt::format(
        "the sample would hold {:.3g} spheres (sample.length_x/y/z, sample.diameter_min/max and sample.porosity), "
        "needing about {:.3g} GB, and this machine has {:.3g} GB; use a smaller box or larger spheres",
        spheres, needed / 1e9, memory / 1e9));
}

// A packing read from a file must be one the contact law can hold: no centre beyond a wall,
// no two spheres through one another (an overlap of 5 % of the smaller radius is some 15 times
// what 1 MPa gives the Table 1 springs).
constexpr double max_overlap_fraction = 0.05;

void check_packing(const System& system, const std::filesystem::path& file) {
  const Particles& p = system.particles;
  const Box& box = system.walls.box;
  for (std::size_t i = 0; i < p.size(); ++i)
    for (int a = 0; a < 3; ++a)
      if (p.position[i][a] < box.lower[a] || p.position[i][a] > box.upper[a])
        throw io::ScenarioError(fmt::format(
            "{}: the sphere at ({:.6g}, {:.6g}, {:.6g}) m lies outside the box given by its '# box' line "
            "([{:.6g}, {:.6g}] along {}); correct the box or the sphere",
            file.string(), p.position[i].x, p.position[i].y, p.position[i].z, box.lower[a], box.upper[a], "xyz"[a]));
  const double porosity = 1.0 - p.solid_volume() / box.volume();
  if (!(porosity > 0.0 && porosity < 1.0))
    throw io::ScenarioError(fmt::format("{}: the spheres fill {:.4g} of the box's volume (porosity {:.4g}, outside "
                                        "(0, 1)); correct the '# box' line or the radii",
                                        file.string(), 1.0 - porosity, porosity));
  const auto& first = system.neighbours.first();
  const auto& partner = system.neighbours.partner();
  for (std::size_t k = 0; k < partner.size(); ++k) {
    const std::uint32_t i = first[k], j = partner[k];
    const double overlap = sphere_pair(p.position[i], p.radius[i], p.position[j], p.radius[j]).overlap;
    if (overlap > max_overlap_fraction * std::min(p.radius[i], p.radius[j]))
      throw io::ScenarioError(fmt::format(
          "{}: the spheres at ({:.6g}, {:.6g}, {:.6g}) and ({:.6g}, {:.6g}, {:.6g}) m overlap by {:.3g} m, {:.3g} of "
          "the smaller radius (at most {} is a packing the contacts can hold); check the file's units and columns "
          "(x y z radius, in metres)",
          file.string(), p.position[i].x, p.position[i].y, p.position[i].z, p.position[j].x, p.position[j].y,
          p.position[j].z, overlap, overlap / std::min(p.radius[i], p.radius[j]), max_overlap_fraction));
  }
}

}  // namespace

System make_system(const io::Scenario& scenario, std::ostream& log) {
  const io::ParameterSet& g = scenario.global;
  System system;
  system.model = contact_model_from(g);
  system.damping = g.real("integration.damping");
  if (g.text("sample.source") == "file") {
    const auto path = scenario.base_directory / g.text("sample.file");
    const io::SpherePacking packing = io::read_sphere_file(path);
    for (std::size_t i = 0; i < packing.centre.size(); ++i)
      system.particles.add_sphere(packing.centre[i], packing.radius[i], g.real("sample.density"));
    system.walls.box = packing.walls();
    // As generated samples are: a file from another code may list its spheres in any order,
    // which scatters each sphere's partners through memory (engineering notes).
    const bool renumbered = g.text("sample.numbering") == "spatial";
    if (renumbered) {
      const double largest = 2.0 * *std::max_element(packing.radius.begin(), packing.radius.end());
      renumber(system.particles, morton_order(system.particles, system.walls.box, largest));
    }
    const double smallest = 2.0 * *std::min_element(packing.radius.begin(), packing.radius.end());
    set_time_step_and_skin(system, g, smallest);
    system.prepare();
    check_packing(system, path);
    fmt::print(log, "sample: {} spheres read from {}{}\n", system.particles.size(), path.string(),
               renumbered ? ", renumbered along a Morton curve" : "");
    if (!packing.box)
      fmt::print(log, "note: {} has no '# box x_min x_max y_min y_max z_min z_max' line: the walls are placed at "
                 "the spheres' bounding box, touching the outermost spheres without load (a packing that was under "
                 "stress starts unloaded)\n",
                 path.string());
  } else {
    GenerationSettings settings = generation_from(g);
    check_memory_for(expected_sphere_count(settings));
    const auto full_radii = place_spheres(system, settings);
    set_time_step_and_skin(system, g, settings.diameter_min);
    // Preparation in simulated time, where asked: the steps it takes at this time step.
    const auto steps_in = [&](double time) { return static_cast<long>(std::llround(time / system.time_step)); };
    if (const auto growth = g.optional_real("sample.growth_time")) settings.growth_steps = std::max(steps_in(*growth), 1L);
    if (const auto settle = g.optional_real("sample.settle_time")) settings.settle_steps = steps_in(*settle);
    const auto started = std::chrono::steady_clock::now();
    grow_to_full_size(system, settings, full_radii);
    fmt::print(log, "sample: {} spheres generated (seed {}) by radius expansion in {:.1f} s\n",
               system.particles.size(), settings.seed,
               std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count());
  }
  const Box& box = system.walls.box;
  fmt::print(log, "sample: box {:.6g} x {:.6g} x {:.6g} m, porosity {:.4f}\n", box.length(0), box.length(1),
             box.length(2), 1.0 - system.particles.solid_volume() / box.volume());
  if (system.model.friction != laws::FrictionLawKind::coulomb) log_contact_model(system.model, log);
  const double critical = critical_time_step(system.particles, system.max_stiffness());
  fmt::print(log, "time step {:.4g} s (sqrt(m_min/k_max) = {:.4g} s), neighbour skin {:.4g} m, damping {}\n",
             system.time_step, critical, system.neighbours.skin(), system.damping);
  if (system.time_step > noisy_time_step_ratio * critical)
    fmt::print(log, "warning: the time step is {:.3g} x sqrt(m_min/k_max); above about {} a packing does not come "
               "to rest (integration.time_step_safety, default 0.2)\n",
               system.time_step / critical, noisy_time_step_ratio);
  return system;
}

namespace {

// Log lines go to the caller's stream and into run.log.
class RunLog {
 public:
  explicit RunLog(std::ostream& out) : out_(out) {}
  void write(const std::string& text) {
    out_ << text << std::flush;
    kept_ += text;
  }
  const std::string& text() const { return kept_; }
  // Takes up a log written before a checkpoint, without printing it again.
  void continue_from(std::string text) { kept_ = std::move(text); }

 private:
  std::ostream& out_;
  std::string kept_;
};

// `steps_timed`: the steps `wall_seconds` covers (fewer than the stage's where it was resumed).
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

// Where a stage's wall time went, thread by thread (each block's thread: its pair loop, the
// cross pairs within it, its finishing) and outside them all (the serial parts, measurements,
// outputs): one line, as LAMMPS closes a run with its loop time's breakdown. Empty where the
// phases were not timed (no OpenMP) or the number of threads changed within the stage.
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

}  // namespace

namespace {

// Physical time at the start of the stage after the first `count` of `finished` (s).
double physical_time_before(const std::vector<StageReport>& finished, std::size_t count) {
  double time = 0.0;
  for (std::size_t k = 0; k < count; ++k) time += finished[k].outcome.physical_duration;
  return time;
}

// An accelerated stage's physical time (its check is a second run at another scale: README).
std::string accelerated_stage_summary(std::size_t k, const StageSettings& stage, const StageOutcome& outcome) {
  if (stage.acceleration.automatic)
    return fmt::format("stage {} '{}': accelerated automatically (stage.auto_acceleration), {:.6g} times at the end: "
                       "{:.6g} s of physical time\n",
                       k, stage.name, outcome.final_rate_time_scale, outcome.physical_duration);
  return fmt::format("stage {} '{}': accelerated {:.6g} times (stage.rate_time_scale): {:.6g} s of physical time\n", k,
                     stage.name, stage.rate_time_scale, outcome.physical_duration);
}

// A stage's scale in stages.csv: its own, or where automatic, the mean (physical over simulated time).
double mean_rate_time_scale(const io::Scenario& scenario, std::size_t k, const StageOutcome& outcome) {
  if (!scenario.stages[k].boolean("stage.auto_acceleration")) return scenario.stages[k].real("stage.rate_time_scale");
  return outcome.duration > 0.0 ? outcome.physical_duration / outcome.duration : outcome.final_rate_time_scale;
}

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

// True where the checkpoint's resolved scenario, read by this version (keys it lacks at their
// defaults, which keep the behaviour of the version that wrote it), is the scenario resumed
// now: a run started by an earlier version goes on with a later one.
bool same_run_with_newer_keys(const std::string& saved_toml, const std::string& scenario_toml) {
  try {
    return io::resolved_scenario_toml(io::parse_scenario(saved_toml, "checkpoint's scenario", ".")) == scenario_toml;
  } catch (const std::exception&) {
    return false;  // a key this version no longer knows: not the same run
  }
}

// The system and what the run had done, from the checkpoint in `output_directory`.
System resumed_system(const io::Scenario& scenario, const std::string& scenario_toml,
                      const std::filesystem::path& output_directory, RunProgress& saved) {
  System system;
  system.model = contact_model_from(scenario.global);
  read_checkpoint(checkpoint_path(output_directory), saved, system);
  if (saved.scenario_toml != scenario_toml && !same_run_with_newer_keys(saved.scenario_toml, scenario_toml))
    throw std::runtime_error(fmt::format(
        "cannot resume in '{}': its checkpoint is of another scenario (resolved, first difference at {}); "
        "resume with the scenario it was started with",
        output_directory.string(), first_difference(saved.scenario_toml, scenario_toml)));
  if (saved.stage >= scenario.stages.size())
    throw std::runtime_error(fmt::format("checkpoint in '{}': stage {} of {}", output_directory.string(), saved.stage,
                                         scenario.stages.size()));
  return system;
}

// stages.csv: a row per finished stage, and a last row marked failed for the stage the physics
// stopped (`failed`: its name), if any.
void write_stage_table(const std::filesystem::path& path, const io::Scenario& scenario,
                       const std::vector<StageReport>& reports, const std::optional<std::string>& failed) {
  io::AtomicFile stages(path);
  stages.write("stage,name,end,start_time_s,duration_s,steps,p_Pa,q_Pa,axial_strain,volumetric_strain,porosity,"
               "rate_time_scale,physical_start_time_s,physical_duration_s\n");
  double start = 0.0;
  for (std::size_t k = 0; k < reports.size(); ++k) {
    const auto& r = reports[k];
    const Measurement& m = r.outcome.last;
    stages.write(fmt::format("{},{},{},{},{},{},{},{},{},{},{},{},{},{}\n", k, r.name, to_string(r.outcome.end), start,
                             r.outcome.duration, r.outcome.steps, m.mean_stress, m.deviator_stress, m.axial_strain,
                             m.volumetric_strain, m.porosity, mean_rate_time_scale(scenario, k, r.outcome),
                             physical_time_before(reports, k), r.outcome.physical_duration));
    start += r.outcome.duration;
  }
  if (failed) stages.write(fmt::format("{},{},failed,{},,,,,,,,,{},\n", reports.size(), *failed, start,
                                       physical_time_before(reports, reports.size())));
  stages.commit();
}

// Steps a stage may count (a long holds 9.2e18): 1e15 is 30 years at 1e6 steps a second.
constexpr double max_stage_steps = 1e15;

// What makes a scenario impossible to run though each key is valid alone: no stage, a stage
// longer than any run can count in steps, or a temperature and activation energy (of the contacts or of a stage) for which eq. (1)'s A or B
// is not a positive finite number (exp(-dF/RT) underflows below about 1e-308).
void check_runnable(const io::Scenario& scenario, double time_step) {
  if (scenario.stages.empty())
    throw io::ScenarioError("the scenario has no [[stage]]: nothing would run; add stages (`creepdem "
                            "default-scenario` prints a complete scenario)");
  for (std::size_t k = 0; k < scenario.stages.size(); ++k) {
    const double steps = scenario.stages[k].real("stage.max_duration") / time_step;
    if (!(steps <= max_stage_steps))
      throw io::ScenarioError(fmt::format(
          "stage {} ('{}'): stage.max_duration = {} s is {:.3g} time steps of {:.4g} s, more than any run can take "
          "({:.0e}); shorten it or leave integration.time_step at its default",
          k + 1, scenario.stages[k].text("stage.name"), scenario.stages[k].real("stage.max_duration"), steps,
          time_step, max_stage_steps));
  }
  const laws::ContactModel model = contact_model_from(scenario.global);
  if (model.friction == laws::FrictionLawKind::coulomb) return;
  laws::RateProcessInputs inputs = model.rate_inputs;
  for (std::size_t k = 0; k <= scenario.stages.size(); ++k) {
    const laws::RateProcess law = laws::RateProcess::from(inputs);
    const bool sound = std::isfinite(law.rate_prefactor) && law.rate_prefactor > 0.0 &&
                       std::isfinite(law.friction_scale) && law.friction_scale > 0.0;
    if (!sound)
      throw io::ScenarioError(fmt::format(
          "{}: T = {} K and dF = {} J/mol give A = {:.3g} m/s and B = {:.3g} in eq. (1), which the rate process "
          "cannot use (A must be a positive number: exp(-dF/RT) = exp({:.4g}) underflows); raise the temperature "
          "or lower the activation energy",
          k == 0 ? std::string("contact") : fmt::format("stage {}", k), inputs.temperature, inputs.activation_energy,
          law.rate_prefactor, law.friction_scale, -inputs.activation_energy / (constants::codata.gas_constant * inputs.temperature)));
    if (k == scenario.stages.size()) break;
    const io::ParameterSet& stage = scenario.stages[k];
    if (const auto t = stage.optional_real("stage.temperature")) inputs.temperature = *t;
    if (const auto e = stage.optional_real("stage.activation_energy")) inputs.activation_energy = *e;
  }
}

// A stage whose strain or deviator limit already held at its start ends at its first check,
// which is seldom what was meant (a limit counted from another reference, a sign): said so.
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

}  // namespace

RunResult run_scenario(const io::Scenario& scenario, const std::filesystem::path& output_directory, std::ostream& out,
                       const RunOptions& options) {
  const io::ParameterSet& g = scenario.global;
  const long checkpoint_every = g.integer("output.checkpoint_every_steps");
  const double checkpoint_seconds = g.real("output.checkpoint_every_seconds");
  RunLog log(out);
  const std::string scenario_toml = io::resolved_scenario_toml(scenario);
  RunProgress saved;
  System system;
  std::optional<io::FolderLock> lock;
  std::string stale_lock;
  if (options.resume) {
    lock.emplace(output_directory, stale_lock);
    system = resumed_system(scenario, scenario_toml, output_directory, saved);
    log.continue_from(saved.log);
    log.write(fmt::format("resumed from {} in stage {} '{}' after {} of its steps, t = {:.6g} s\n",
                          checkpoint_path(output_directory).string(), saved.stage,
                          StageSettings::from(scenario.stages[saved.stage]).name, saved.within_stage.step, system.time));
  } else {
    if (std::filesystem::exists(checkpoint_path(output_directory)))
      log.write(fmt::format("note: {} holds the checkpoint of a run that did not end; this run starts afresh "
                            "and removes it (--resume goes on from it instead)\n",
                            output_directory.string()));
    std::ostringstream setup;
    system = make_system(scenario, setup);  // a sample file's errors first
    check_runnable(scenario, system.time_step);
    log.write(setup.str());
    std::filesystem::create_directories(output_directory);
    lock.emplace(output_directory, stale_lock);
    remove_earlier_outputs(output_directory, log);
    io::write_file_atomically(output_directory / "config.toml", scenario_toml);
  }
  if (!stale_lock.empty()) log.write(stale_lock);

  ServoSettings servo{g.real("servo.gain_factor"), g.real("servo.max_wall_speed"),
                      g.optional_real("servo.time_constant").value_or(0.0)};
  StrainReference reference = options.resume ? saved.reference : StrainReference::of(system.walls.box);
  io::Progress progress(g.text("output.progress"));
  // A resumed run goes on with the partial files the stopped one left, cut back to its checkpoint.
  const auto output_file = [&](const char* name, std::uint64_t bytes_kept, std::optional<std::uint32_t> kept_crc32) {
    return options.resume ? io::AtomicFile(output_directory / name, bytes_kept, kept_crc32)
                          : io::AtomicFile(output_directory / name);
  };
  io::AtomicFile timeseries = output_file("timeseries.csv", saved.timeseries_bytes, saved.timeseries_crc32);
  io::AtomicFile rates = output_file("creep_rates.csv", saved.creep_rates_bytes, saved.creep_rates_crc32);
  if (!options.resume) {
    timeseries.write(io::timeseries_header());
    rates.write("stage,time_in_stage_s,time_s,axial_strain,axial_strain_rate_per_s,physical_time_in_stage_s,"
                "physical_axial_strain_rate_per_s\n");
  }

  std::vector<StageReport> reports = options.resume ? saved.finished : std::vector<StageReport>{};
  // ParaView snapshots, numbered in order; a stage's start repeats the state its predecessor
  // ended in, and is not written twice.
  std::vector<double> snapshot_times = options.resume ? saved.snapshot_times : std::vector<double>{};
  const auto write_snapshot = [&] {
    if (!snapshot_times.empty() && snapshot_times.back() == system.time) return;
    io::write_snapshot(output_directory / snapshot_folder, static_cast<long>(snapshot_times.size()), system);
    snapshot_times.push_back(system.time);
    io::write_snapshot_collection(output_directory / "snapshots.pvd", snapshot_folder, snapshot_times);
  };
  const auto run_started = std::chrono::steady_clock::now();
  auto last_checkpoint = run_started;
  const auto seconds_since = [](std::chrono::steady_clock::time_point t) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
  };
  // Asked once per check; once true it stays true (the stop it asked for is under way).
  bool stopping = false;
  const auto stop_now = [&] {
    stopping = stopping || (options.stop_after_seconds && seconds_since(run_started) >= *options.stop_after_seconds) ||
               (options.stop_requested && options.stop_requested());
    return stopping;
  };
  for (std::size_t k = options.resume ? saved.stage : 0; k < scenario.stages.size(); ++k) {
    const StageSettings stage = StageSettings::from(scenario.stages[k]);
    const StageProgress* resume_from = options.resume && k == saved.stage ? &saved.within_stage : nullptr;
    io::RowContext row{static_cast<int>(k), resume_from ? resume_from->start_time : system.time,
                       g.real("output.reference_pressure"), 0.0, stage.rate_time_scale,
                       physical_time_before(reports, reports.size())};
    std::optional<Measurement> previous = resume_from ? saved.previous_row : std::nullopt;
    Recorder recorder{g.integer("output.every_steps"), {g.real("output.sliding_speed_threshold")},
                      [&](const Measurement& m, const StageClock& clock) {
                        row.rate_time_scale = clock.rate_time_scale;
                        row.physical_time_in_stage = clock.physical_time;
                        row.inertial_number = clock.inertial_number;
                        row.axial_strain_rate = previous && m.time > previous->time
                                                    ? (m.axial_strain - previous->axial_strain) / (m.time - previous->time)
                                                    : 0.0;
                        timeseries.write(io::timeseries_row(m, row));
                        previous = m;
                      },
                      g.integer("output.snapshot_every_steps"),
                      write_snapshot};
    CheckpointHook checkpoints;
    checkpoints.every_steps = checkpoint_every;
    // A stop after a wall time is a checkpoint due then, whatever the intervals.
    checkpoints.due_by_time = [&] {
      return (checkpoint_seconds > 0.0 && seconds_since(last_checkpoint) >= checkpoint_seconds) ||
             stop_now();
    };
    checkpoints.save = [&](const StageProgress& now) {
      write_checkpoint(checkpoint_path(output_directory),
                       {scenario_toml, k, now, reference, previous, reports, timeseries.flushed_size(),
                        rates.flushed_size(), timeseries.checksum(), rates.checksum(), log.text(), snapshot_times},
                       system);
      last_checkpoint = std::chrono::steady_clock::now();
      return !stop_now();
    };
    const auto started = std::chrono::steady_clock::now();
    const std::vector<BlockPhaseSeconds> phases_before = system.pair_scratch.phase_seconds;
    const laws::RateProcessInputs rate_before = system.model.rate_inputs;
    std::optional<StageOutcome> ran;
    try {
      ran = run_stage(system, stage, servo, reference, recorder, progress, checkpoints, resume_from);
    } catch (const PhysicsError& e) {
      // The rows so far stay, in their .part files; run.log says what went wrong.
      timeseries.keep_partial();
      rates.keep_partial();
      log.write(fmt::format("error: {}\n", e.what()));
      write_stage_table(output_directory / "stages.csv", scenario, reports, stage.name);
      io::write_file_atomically(output_directory / "run.log", log.text());
      throw;
    } catch (const std::exception& e) {
      // A write that failed (a full disk): the last checkpoint and the rows it counts stay, so
      // that --resume goes on once the cause is gone.
      timeseries.keep_partial();
      rates.keep_partial();
      log.write(fmt::format("error: {}\n", e.what()));
      try {
        io::write_file_atomically(output_directory / "run.log", log.text());
      } catch (const std::exception&) {  // the disk that failed may refuse this too
      }
      throw;
    }
    if (!ran) {
      timeseries.keep_partial();  // for the resumed run to go on with
      rates.keep_partial();
      log.write(fmt::format("stopped in stage {} '{}' at t = {:.6g} s, after {:.1f} s of wall time, with a checkpoint "
                            "in {}: go on with `creepdem run SCENARIO --out {} --resume`\n",
                            k, stage.name, system.time, std::chrono::duration<double>(std::chrono::steady_clock::now() - run_started).count(),
                            checkpoint_path(output_directory).string(), output_directory.string()));
      io::write_file_atomically(output_directory / "run.log", log.text());
      return {reports, false};
    }
    const StageOutcome& outcome = *ran;
    // A resumed stage set its rate process before the checkpoint: said again here.
    const bool rate_set_here = resume_from && (stage.temperature || stage.activation_energy);
    if (system.model.friction != laws::FrictionLawKind::coulomb &&
        (rate_set_here || rate_before.temperature != system.model.rate_inputs.temperature ||
         rate_before.activation_energy != system.model.rate_inputs.activation_energy)) {
      std::ostringstream changed;
      fmt::print(changed, "stage {} '{}' set the rate process: ", k, stage.name);
      log_contact_model(system.model, changed);
      log.write(changed.str());
    }
    timeseries.flush();
    // An automatic stage's windows run on the physical clock, the others' on the simulated one.
    for (const analysis::RateSample& r : outcome.rates)
      rates.write(stage.acceleration.automatic
                      ? fmt::format("{},{},{},{},{},{},{}\n", k, r.simulated_time, row.stage_start_time + r.simulated_time,
                                    r.strain, r.simulated_rate, r.time, r.rate)
                      : fmt::format("{},{},{},{},{},{},{}\n", k, r.time, row.stage_start_time + r.time, r.strain, r.rate,
                                    stage.rate_time_scale * r.time, r.rate / stage.rate_time_scale));
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    const long steps_timed = outcome.steps - (resume_from ? resume_from->step : 0);
    log.write(stage_summary(k, stage, outcome, wall, steps_timed, system.particles.size()));
    log.write(met_at_once_warning(k, stage, outcome));
    if (stage.rate_time_scale != 1.0 || stage.acceleration.automatic) log.write(accelerated_stage_summary(k, stage, outcome));
    log.write(stage_time_breakdown(k, stage, phases_before, system.pair_scratch.phase_seconds, wall));
    reports.push_back({stage.name, outcome});
  }
  timeseries.commit();
  rates.commit();

  write_stage_table(output_directory / "stages.csv", scenario, reports, std::nullopt);
  if (g.boolean("output.final_state"))
    io::write_sphere_file(output_directory / "final_state.csv", system.particles, system.walls.box);
  if (g.boolean("output.final_contacts")) io::write_contact_file(output_directory / "final_contacts.csv", system);
  io::write_file_atomically(output_directory / "run.log", log.text());
  // Ended: a checkpoint left behind would only invite resuming a finished run.
  std::error_code ignored;
  std::filesystem::remove(checkpoint_path(output_directory), ignored);
  return {reports, true};
}

}  // namespace creepdem
