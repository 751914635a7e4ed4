#include "creepdem/io/scenario.hpp"

#include <fmt/format.h>

#include <sstream>
#include <tuple>
#include <toml++/toml.h>

#include "creepdem/io/toml_values.hpp"
#include "creepdem/laws/registry.hpp"

namespace creepdem::io {
namespace {

using detail::location;
using detail::to_value;

std::string known_keys_of(std::string_view section) {
  std::vector<std::string> names;
  for (const KeySpec& spec : key_specs())
    if (spec.key.starts_with(std::string(section) + ".")) names.push_back(spec.key.substr(section.size() + 1));
  return fmt::format("{}", fmt::join(names, ", "));
}

void read_section(const toml::table& table, const std::string& section, ParameterSet& into, std::string_view source) {
  for (const auto& [name, node] : table) {
    const std::string key = section + "." + std::string(name.str());
    const std::string where = location(source, node);
    const KeySpec* spec = find_key(key);
    if (spec == nullptr)
      throw ScenarioError(fmt::format("{}: unknown key '{}'; keys of [{}] are: {}", where, key, section,
                                      known_keys_of(section)));
    Value value = to_value(*spec, node, where);
    validate(*spec, value, where);
    into.set(key, std::move(value));
  }
}

void fill_defaults(ParameterSet& set, std::string_view prefix) {
  for (const KeySpec& spec : key_specs())
    if (spec.key.starts_with(prefix) && spec.default_value && !set.has(spec.key)) set.set(spec.key, *spec.default_value);
}

}  // namespace

namespace {

bool accelerable_friction_law(std::string_view name) {
  const auto index = laws::FrictionLaws::find(name);
  return index && laws::FrictionLaws::property(*index, []<typename Law>(std::type_identity<Law>) { return Law::accelerable; });
}

// The names of the laws a creep acceleration may scale, quoted: "rate_process".
std::string accelerable_friction_laws() {
  std::vector<std::string> names;
  for (std::string_view name : laws::FrictionLaws::names)
    if (accelerable_friction_law(name)) names.push_back(fmt::format("\"{}\"", name));
  return fmt::format("{}", fmt::join(names, " or "));
}

}  // namespace

void check_consistency_of(const Scenario& s, std::string_view source) {
  const ParameterSet& g = s.global;
  if (g.real("sample.diameter_min") > g.real("sample.diameter_max"))
    throw ScenarioError(fmt::format("{}: key 'sample.diameter_min' = {} is not allowed: expected <= sample.diameter_max = {} (m)",
                                    source, g.real("sample.diameter_min"), g.real("sample.diameter_max")));
  for (std::size_t k = 0; k < s.stages.size(); ++k) {
    const ParameterSet& stage = s.stages[k];
    if (stage.has("stage.stop_mobilisation") && !stage.has("stage.peak_deviator_stress"))
      throw ScenarioError(fmt::format("{}: stage {} ('{}'): key 'stage.stop_mobilisation' needs "
                                      "'stage.peak_deviator_stress' (qmax, Pa) in the same stage",
                                      source, k + 1, stage.text("stage.name")));
    const bool accelerable = accelerable_friction_law(g.text("contact.friction_law"));
    if (stage.real("stage.rate_time_scale") != 1.0 && !accelerable)
      throw ScenarioError(fmt::format("{}: stage {} ('{}'): key 'stage.rate_time_scale' = {} needs contact.friction_law = "
                                      "{} (a law whose slip rate sets the pace; \"{}\" slides at the pace of the "
                                      "dynamics)",
                                      source, k + 1, stage.text("stage.name"), stage.real("stage.rate_time_scale"),
                                      accelerable_friction_laws(), g.text("contact.friction_law")));
    if (stage.boolean("stage.auto_acceleration") && !accelerable)
      throw ScenarioError(fmt::format("{}: stage {} ('{}'): key 'stage.auto_acceleration' = true needs "
                                      "contact.friction_law = {} (a law whose slip rate sets the pace; \"{}\" slides "
                                      "at the pace of the dynamics)",
                                      source, k + 1, stage.text("stage.name"), accelerable_friction_laws(),
                                      g.text("contact.friction_law")));
    const std::string& walls = g.text("contact.wall_friction_law");
    const bool accelerated = stage.real("stage.rate_time_scale") != 1.0 || stage.boolean("stage.auto_acceleration");
    if (accelerated && walls != laws::Coulomb::name && !accelerable_friction_law(walls))
      throw ScenarioError(fmt::format("{}: stage {} ('{}'): an accelerated stage (stage.rate_time_scale, "
                                      "stage.auto_acceleration) needs contact.wall_friction_law = \"{}\" or {} (the "
                                      "walls' \"{}\" would slide at another pace than the grains)",
                                      source, k + 1, stage.text("stage.name"), laws::Coulomb::name,
                                      accelerable_friction_laws(), walls));
    if (stage.real("stage.rate_time_scale") > stage.real("stage.max_rate_time_scale"))
      throw ScenarioError(fmt::format("{}: stage {} ('{}'): key 'stage.rate_time_scale' = {} is not allowed: expected "
                                      "<= stage.max_rate_time_scale = {}",
                                      source, k + 1, stage.text("stage.name"), stage.real("stage.rate_time_scale"),
                                      stage.real("stage.max_rate_time_scale")));
    const std::string& lateral = stage.text("stage.lateral_control");
    const bool lateral_stress = lateral == "stress" || lateral == "stress_ratio" || lateral == "mean_stress";
    if (stage.boolean("stage.stop_at_target_stress") && stage.text("stage.axial_control") != "stress" &&
        !lateral_stress)
      throw ScenarioError(fmt::format("{}: stage {} ('{}'): key 'stage.stop_at_target_stress' = true needs a "
                                      "stress-controlled wall (stage.axial_control = \"stress\", or "
                                      "stage.lateral_control = \"stress\", \"stress_ratio\" or \"mean_stress\"): "
                                      "with none, no stress target can be reached",
                                      source, k + 1, stage.text("stage.name")));
    const bool varying = stage.real("stage.axial_stress_rate") != 0.0 || stage.real("stage.axial_stress_amplitude") != 0.0 ||
                         stage.real("stage.lateral_stress_rate") != 0.0;
    if (varying && (stage.boolean("stage.auto_acceleration") || stage.real("stage.rate_time_scale") != 1.0))
      throw ScenarioError(fmt::format("{}: stage {} ('{}'): a stress target that varies in time (stage.*_stress_rate, "
                                      "stage.axial_stress_amplitude) runs on simulated time and cannot be combined with "
                                      "an accelerated stage (stage.rate_time_scale, stage.auto_acceleration)",
                                      source, k + 1, stage.text("stage.name")));
    if (stage.boolean("stage.hold_lateral_stress") && lateral != "stress")
      throw ScenarioError(fmt::format("{}: stage {} ('{}'): key 'stage.hold_lateral_stress' = true needs "
                                      "stage.lateral_control = \"stress\" (it holds the lateral stress the stage "
                                      "starts at), not \"{}\"",
                                      source, k + 1, stage.text("stage.name"), lateral));
    for (const auto& [key, control, control_key] :
         {std::tuple{"stage.axial_stress_schedule", stage.text("stage.axial_control"), "stage.axial_control"},
          std::tuple{"stage.lateral_stress_schedule", lateral, "stage.lateral_control"}}) {
      if (stage.text(key).empty()) continue;
      const auto refuse = [&](const std::string& why) {
        throw ScenarioError(fmt::format("{}: stage {} ('{}'): key '{}' = \"{}\" {}", source, k + 1,
                                        stage.text("stage.name"), key, stage.text(key), why));
      };
      if (control != "stress") refuse(fmt::format("needs {} = \"stress\", not \"{}\"", control_key, control));
      if (varying) refuse("replaces the stage's other time-varying targets (stage.*_stress_rate, amplitude): set one");
      if (stage.boolean("stage.auto_acceleration") || stage.real("stage.rate_time_scale") != 1.0)
        refuse("runs on simulated time and cannot be combined with an accelerated stage");
      const bool held = std::string_view(key) == "stage.axial_stress_schedule" ? stage.boolean("stage.hold_axial_stress")
                                                                              : stage.boolean("stage.hold_lateral_stress");
      if (held) refuse("and holding the stress the stage starts at exclude each other");
    }
    const std::string& shear = stage.text("stage.shear_control");
    const bool periodic = g.text("sample.boundary") == "periodic";
    const bool tilting = shear != "fixed" || stage.has("stage.stop_shear_strain") ||
                         stage.has("stage.stop_shear_stress") || stage.text("stage.creep_strain") == "shear";
    if (tilting && !periodic)
      throw ScenarioError(fmt::format("{}: stage {} ('{}'): simple shear (stage.shear_control = \"{}\", "
                                      "stage.stop_shear_strain or _stress, stage.creep_strain = \"shear\") tilts a periodic cell: it needs sample.boundary = "
                                      "\"periodic\" (walls cannot tilt)",
                                      source, k + 1, stage.text("stage.name"), shear));
    if (stage.boolean("stage.hold_shear_stress") && shear != "stress")
      throw ScenarioError(fmt::format("{}: stage {} ('{}'): key 'stage.hold_shear_stress' = true needs "
                                      "stage.shear_control = \"stress\" (it holds the shear stress the stage starts "
                                      "at), not \"{}\"",
                                      source, k + 1, stage.text("stage.name"), shear));
    const std::string& name = stage.text("stage.name");
    if (name.empty() || name.find_first_of(",\"\n") != std::string::npos)
      throw ScenarioError(fmt::format("{}: stage {}: key 'stage.name' = \"{}\" is not allowed: expected a non-empty "
                                      "name without commas or quotes",
                                      source, k + 1, name));
  }
  if (g.text("sample.source") == "file" && g.text("sample.file").empty())
    throw ScenarioError(fmt::format("{}: key 'sample.file' = \"\" is not allowed: sample.source = \"file\" needs a file name",
                                    source));
}

Scenario parse_scenario(std::string_view toml_text, std::string_view source_name,
                        const std::filesystem::path& base_directory) {
  const toml::table root = detail::parse_toml(toml_text, source_name);
  Scenario scenario;
  scenario.base_directory = base_directory;
  for (const auto& [name, node] : root) {
    const std::string section(name.str());
    const std::string where = location(source_name, node);
    if (section == "stage") {
      const toml::array* stages = node.as_array();
      if (stages == nullptr || !stages->is_array_of_tables())
        throw ScenarioError(fmt::format("{}: 'stage' must be written as [[stage]] tables", where));
      for (const toml::node& stage : *stages) {
        ParameterSet set;
        read_section(*stage.as_table(), "stage", set, source_name);
        fill_defaults(set, "stage.");
        scenario.stages.push_back(std::move(set));
      }
      continue;
    }
    const bool known = section == "sample" || section == "contact" || section == "integration" || section == "servo" ||
                       section == "output";
    if (!known || !node.is_table())
      throw ScenarioError(fmt::format(
          "{}: unknown section '{}'; allowed: [sample], [contact], [integration], [servo], [output], [[stage]]", where,
          section));
    read_section(*node.as_table(), section, scenario.global, source_name);
  }
  for (const char* prefix : {"sample.", "contact.", "integration.", "servo.", "output."})
    fill_defaults(scenario.global, prefix);
  check_consistency_of(scenario, source_name);
  return scenario;
}

Scenario load_scenario(const std::filesystem::path& file) {
  return parse_scenario(detail::read_text_file(file, "scenario file"), file.string(), file.parent_path());
}

std::string_view default_scenario_text() {
  return R"(# creepdem built-in default: the paper's workflow (Kwok & Bolton 2010, "Simulation steps")
# on the Table 1 sample, shortened to run in minutes: radius expansion, isotropic compression
# to p0 = 1 MPa, drained triaxial compression at 5 %/s to q = 0.5 MPa (q/p0 = 0.5), then
# 20 ms of drained creep at that stress (the paper runs 40 s: see examples/kwok2010/).
[sample]
source = "generate"
length_x = 0.02
length_y = 0.02
length_z = 0.04
diameter_min = 1.5e-3
diameter_max = 2.0e-3
density = 2650.0
porosity = 0.4
seed = 1

[contact]
normal_stiffness = 1e6
tangential_stiffness = 1e6
friction_law = "rate_process"
temperature = 293.0
flow_unit = 2.8e-10
bonds_per_newton = 1e9
activation_energy = 105e3

[output]
every_steps = 1000
snapshot_every_steps = 20000   # ParaView: snapshots.pvd, about 1 MB a snapshot

[[stage]]
name = "isotropic"
axial_stress = 1e6
lateral_stress = 1e6
stop_at_target_stress = true
max_duration = 0.5

[[stage]]
name = "triaxial"
axial_control = "velocity"
axial_velocity = 0.001
velocity_ramp_time = 0.08
lateral_stress = 1e6
zero_strain = true
stop_deviator_stress = 5e5
max_duration = 1.0

[[stage]]
name = "creep"
hold_axial_stress = true
lateral_stress = 1e6
max_duration = 0.02
)";
}

std::string resolved_scenario_toml(const Scenario& scenario) {
  auto to_node_value = [](toml::table& table, const std::string& name, const Value& value) {
    std::visit([&](const auto& v) { table.insert_or_assign(name, v); }, value);
  };
  toml::table root;
  for (const auto& [key, value] : scenario.global.values()) {
    const auto dot = key.find('.');
    const std::string section = key.substr(0, dot);
    if (!root.contains(section)) root.insert(section, toml::table{});
    to_node_value(*root[section].as_table(), key.substr(dot + 1), value);
  }
  toml::array stages;
  for (const ParameterSet& stage : scenario.stages) {
    toml::table t;
    for (const auto& [key, value] : stage.values()) to_node_value(t, key.substr(key.find('.') + 1), value);
    stages.push_back(std::move(t));
  }
  if (!stages.empty()) root.insert("stage", std::move(stages));
  std::ostringstream out;
  out << "# Resolved scenario: every key with the value the run used.\n" << root << "\n";
  return out.str();
}

}  // namespace creepdem::io

namespace creepdem::io {

namespace {

// A key added with a default other than the behaviour before it: the value that behaviour had,
// for a saved scenario that lacks the key (automatic stages only, where it acts).
struct EarlierBehaviour {
  std::string_view key;
  double value;
};
constexpr EarlierBehaviour earlier_behaviours[] = {{"stage.scale_start_time", 0.0}};

}  // namespace

std::string saved_scenario_as_read(const std::string& saved_toml) {
  try {
    Scenario saved = parse_scenario(saved_toml, "saved scenario", ".");
    // Which keys each stage was saved with: the parsed stages hold every key, defaults included.
    const toml::table document = detail::parse_toml(saved_toml, "saved scenario");
    const toml::array* stage_tables = document["stage"].as_array();
    for (std::size_t s = 0; s < saved.stages.size(); ++s) {
      ParameterSet& stage = saved.stages[s];
      const toml::table* table = stage_tables != nullptr ? stage_tables->get_as<toml::table>(s) : nullptr;
      if (!stage.boolean("stage.auto_acceleration")) continue;
      for (const EarlierBehaviour& earlier : earlier_behaviours) {
        const std::string_view name = earlier.key.substr(earlier.key.find('.') + 1);
        if (table == nullptr || !table->contains(name)) stage.set(std::string(earlier.key), earlier.value);
      }
    }
    return resolved_scenario_toml(saved);
  } catch (const std::exception&) {
    return saved_toml;  // a key this version no longer knows: another scenario
  }
}

bool same_resolved_scenario(const std::string& saved_toml, const std::string& resolved_toml) {
  return saved_toml == resolved_toml || saved_scenario_as_read(saved_toml) == resolved_toml;
}

}  // namespace creepdem::io
