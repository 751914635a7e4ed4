#include "creepdem/protocol/system_setup.hpp"

#include <fmt/format.h>
#include <fmt/ostream.h>

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ostream>

#include "creepdem/geometry/sphere_pair.hpp"
#include "creepdem/integrate/integrator.hpp"
#include "creepdem/io/sphere_file.hpp"
#include "creepdem/particles/spatial_order.hpp"
#include "creepdem/protocol/sample_generation.hpp"

namespace creepdem {

laws::ContactModel contact_model_from(const io::ParameterSet& g) {
  laws::ContactModel model;
  model.normal = *laws::NormalLaws::find(g.text("contact.normal_law"));
  model.tangential = *laws::TangentialLaws::find(g.text("contact.tangential_law"));
  for (const auto& [key, value] : model.spring_values.entries()) model.spring_values.set(key, g.real(key));
  model.friction = *laws::FrictionLaws::find(g.text("contact.friction_law"));
  for (const auto& [key, value] : model.friction_values.entries()) model.friction_values.set(key, g.real(key));
  model.wall = {g.optional_real("contact.wall_normal_stiffness"), g.optional_real("contact.wall_shear_modulus"),
                g.optional_real("contact.wall_poisson_ratio")};
  model.wall_friction = *laws::FrictionLaws::find(g.text("contact.wall_friction_law"));
  model.wall_friction_coefficient = g.real("contact.wall_friction_coefficient");
  model.rolling = *laws::RollingLaws::find(g.text("contact.rolling_law"));
  for (const auto& [key, value] : model.rolling_values.entries()) model.rolling_values.set(key, g.real(key));
  return model;
}

namespace {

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
  s.periodic = g.text("sample.boundary") == "periodic";
  return s;
}

// Above this fraction of sqrt(m_min/k_max) the small packing's isotropic compression never
// comes to rest (at 0.7 and 1.0; at 0.5 it does): worth a warning.
constexpr double noisy_time_step_ratio = 0.5;

// Explicit integration of a sphere held by several contacts is unstable beyond about
// sqrt(m_min/k_max) (a lone pair: sqrt(2) of it): above it nothing runs. k_max is that of the
// spheres at full size (`largest_radius`: a generated sample is placed at a fraction of it).
void set_time_step_and_skin(System& system, const io::ParameterSet& g, double smallest_diameter,
                            double largest_radius) {
  if (system.particles.size() == 0)
    throw io::ScenarioError("the sample has no spheres: the box is too small for the smallest sphere (or the "
                            "sphere file is empty); enlarge sample.length_x/y/z or lower sample.diameter_min/max");
  const double critical = critical_time_step(system.particles, laws::largest_stiffness(system.model, largest_radius));
  system.time_step = g.optional_real("integration.time_step").value_or(g.real("integration.time_step_safety") * critical);
  if (system.time_step > critical)
    throw io::ScenarioError(fmt::format(
        "integration.time_step = {:.4g} s is {:.3g} x sqrt(m_min/k_max) = {:.4g} s, above which the integration is "
        "unstable; set it to at most {:.4g} s (0.2 x, the default of integration.time_step_safety) or leave it out",
        system.time_step, system.time_step / critical, critical, 0.2 * critical));
  system.neighbours.set_skin(g.optional_real("integration.neighbour_skin").value_or(0.1 * smallest_diameter));
}

// A sphere may touch one image of another only: the cell is more than twice the neighbour
// reach long (the full-size spheres', the skin's) along each axis.
void check_cell(const System& system, double largest_radius, const char* keys) {
  if (!system.periodic) return;
  const double reach = 2.0 * largest_radius + system.neighbours.skin();
  for (int a = 0; a < 3; ++a)
    if (!(system.walls.box.length(a) > 2.0 * reach))
      throw io::ScenarioError(fmt::format(
          "sample.boundary = \"periodic\": the cell is {:.4g} m long along {}, not more than twice the neighbour "
          "reach 2 r_max + skin = {:.4g} m, so a sphere could touch two images of another; make the cell longer "
          "than {:.4g} m ({}) or integration.neighbour_skin smaller",
          system.walls.box.length(a), "xyz"[a], reach, 2.0 * reach, keys));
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
  for (std::size_t i = 0; i < p.size() && !system.periodic; ++i)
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
    const double overlap = sphere_pair_in(system.cell(), p.position[i], p.radius[i], p.position[j], p.radius[j]).overlap;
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
  // A periodic cell has no walls to meet: its box is the cell.
  system.periodic = g.text("sample.boundary") == "periodic";
  system.walls.enabled = !system.periodic;
  system.damping = g.real("integration.damping");
  if (g.text("sample.source") == "file") {
    const auto path = scenario.base_directory / g.text("sample.file");
    const io::SpherePacking packing = io::read_sphere_file(path);
    for (std::size_t i = 0; i < packing.centre.size(); ++i)
      system.particles.add_sphere(packing.centre[i], packing.radius[i], g.real("sample.density"));
    system.walls.box = packing.walls();
    if (system.periodic) {
      if (!packing.box)
        throw io::ScenarioError(fmt::format("{}: sample.boundary = \"periodic\" needs the cell: add a '# box x_min x_max "
                                            "y_min y_max z_min z_max' line to the file",
                                            path.string()));
      // Any image of a sphere is the sphere: the one in the cell is kept.
      const PeriodicCell cell = PeriodicCell::of(system.walls.box, {}, {});
      for (Vec3& x : system.particles.position) x = cell.wrapped(x);
    }
    // As generated samples are: a file from another code may list its spheres in any order,
    // which scatters each sphere's partners through memory (engineering notes).
    const bool renumbered = g.text("sample.numbering") == "spatial";
    if (renumbered) {
      const double largest = 2.0 * *std::max_element(packing.radius.begin(), packing.radius.end());
      renumber(system.particles, morton_order(system.particles, system.walls.box, largest));
    }
    const double smallest = 2.0 * *std::min_element(packing.radius.begin(), packing.radius.end());
    set_time_step_and_skin(system, g, smallest, *std::max_element(packing.radius.begin(), packing.radius.end()));
    check_cell(system, *std::max_element(packing.radius.begin(), packing.radius.end()), "the file's '# box' line");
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
    set_time_step_and_skin(system, g, settings.diameter_min, 0.5 * settings.diameter_max);
    check_cell(system, 0.5 * settings.diameter_max, "sample.length_x/y/z");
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
  fmt::print(log, "sample: {} {:.6g} x {:.6g} x {:.6g} m, porosity {:.4f}\n",
             system.periodic ? "periodic cell" : "box", box.length(0), box.length(1), box.length(2),
             1.0 - system.particles.solid_volume() / box.volume());
  log << laws::spring_log_line(system.model) << laws::friction_log_line(system.model)
      << (system.periodic ? std::string("walls: none (a periodic cell)\n") : laws::wall_friction_log_line(system.model))
      << laws::rolling_log_line(system.model);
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

// Steps a stage may count (a long holds 9.2e18): 1e15 is 30 years at 1e6 steps a second.
constexpr double max_stage_steps = 1e15;

}  // namespace

// exp(-dF/RT) underflows below about 1e-308.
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
  if (!laws::thermally_activated(model)) return;
  laws::RateProcessInputs inputs = laws::rate_inputs_of(model.friction_values);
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

}  // namespace creepdem
