#include "creepdem/io/sweep_file.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <fstream>
#include <optional>
#include <sstream>

#include "creepdem/io/toml_values.hpp"

namespace creepdem::io {
namespace {

// One swept key: where it goes and the values it takes, checked against its spec.
struct Swept {
  std::string key;                   // as written
  std::string spec_key;              // "section.name" or "stage.name"
  std::optional<std::size_t> stage;  // for stage keys
  std::vector<Value> values;
};

std::string stage_names(const Scenario& s) {
  std::vector<std::string> names;
  for (std::size_t k = 0; k < s.stages.size(); ++k) names.push_back(fmt::format("{} '{}'", k, s.stages[k].text("stage.name")));
  return fmt::format("{}", fmt::join(names, ", "));
}

// The stage "stage.SELECTOR.name" means: a number as in stages.csv, or a stage's name.
std::size_t stage_of(const Scenario& base, const std::string& selector, const std::string& where, const std::string& key) {
  if (!selector.empty() && selector.find_first_not_of("0123456789") == std::string::npos) {
    const std::size_t index = std::stoul(selector);
    if (index < base.stages.size()) return index;
  } else {
    std::vector<std::size_t> named;
    for (std::size_t k = 0; k < base.stages.size(); ++k)
      if (base.stages[k].text("stage.name") == selector) named.push_back(k);
    if (named.size() == 1) return named.front();
    if (named.size() > 1)
      throw ScenarioError(fmt::format("{}: key '{}': {} stages are named '{}'; name the stage by its number instead "
                                      "(stages: {})", where, key, named.size(), selector, stage_names(base)));
  }
  throw ScenarioError(fmt::format("{}: key '{}' names no stage of the scenario; stage keys are stage.NAME.key or "
                                  "stage.N.key, and its stages are: {}", where, key, stage_names(base)));
}

Swept read_swept(const Scenario& base, const std::string& key, const toml::node& node, std::string_view source) {
  const std::string where = detail::location(source, node);
  Swept swept{key, key, std::nullopt, {}};
  if (key.starts_with("stage.")) {
    const std::size_t dot = key.find('.', 6);
    if (dot == std::string::npos)
      throw ScenarioError(fmt::format("{}: key '{}': stage keys are stage.NAME.key or stage.N.key", where, key));
    swept.stage = stage_of(base, key.substr(6, dot - 6), where, key);
    swept.spec_key = "stage." + key.substr(dot + 1);
  }
  const KeySpec* spec = find_key(swept.spec_key);
  if (spec == nullptr)
    throw ScenarioError(fmt::format("{}: unknown key '{}' in [values] (creepdem --help-keys lists them)", where,
                                    swept.spec_key));
  const toml::array* list = node.as_array();
  if (list == nullptr || list->empty())
    throw ScenarioError(fmt::format("{}: key '{}' in [values] must list the values to run, e.g. [1, 2]", where, key));
  for (const toml::node& element : *list) {
    const std::string at = detail::location(source, element);
    Value value = detail::to_value(*spec, element, at);
    validate(*spec, value, at);
    swept.values.push_back(std::move(value));
  }
  return swept;
}

// As format_value writes it, strings without their quotes (CSV cells).
std::string written(const Value& value) {
  return std::visit([](const auto& v) { return fmt::format("{}", v); }, value);
}

}  // namespace

SweepPlan parse_sweep(std::string_view text, std::string_view source_name, const std::filesystem::path& base_directory) {
  const toml::table root = detail::parse_toml(text, source_name);
  for (const auto& [name, node] : root)
    if (name != "scenario" && name != "combine" && name != "values")
      throw ScenarioError(fmt::format("{}: unknown key '{}' in a sweep file; allowed: scenario, combine, [values]",
                                      detail::location(source_name, node), name.str()));
  const auto scenario_file = root["scenario"].value<std::string>();
  if (!scenario_file)
    throw ScenarioError(fmt::format("{}: a sweep needs scenario = \"FILE.toml\", the scenario it varies", source_name));
  const std::string combine = root["combine"].value_or(std::string("product"));
  if (combine != "product" && combine != "zip")
    throw ScenarioError(fmt::format("{}: key 'combine' = \"{}\" is not allowed: expected one of: product, zip",
                                    source_name, combine));
  const Scenario base = load_scenario(base_directory / *scenario_file);
  const toml::table* values = root["values"].as_table();
  if (values == nullptr || values->empty())
    throw ScenarioError(fmt::format("{}: a sweep needs a [values] table: each swept key and the list of its values",
                                    source_name));

  std::vector<Swept> swept;
  SweepPlan plan;
  // In the file's order (a TOML table keeps its keys sorted).
  std::vector<std::pair<std::string, const toml::node*>> listed;
  for (const auto& [key, node] : *values) listed.emplace_back(std::string(key.str()), &node);
  std::stable_sort(listed.begin(), listed.end(), [](const auto& a, const auto& b) {
    const auto &at = a.second->source().begin, &bt = b.second->source().begin;
    return std::pair(at.line, at.column) < std::pair(bt.line, bt.column);
  });
  for (const auto& [key, node] : listed) {
    swept.push_back(read_swept(base, key, *node, source_name));
    plan.keys.push_back(swept.back().key);
  }
  std::size_t runs = combine == "zip" ? swept.front().values.size() : 1;
  for (const Swept& s : swept) {
    if (combine == "product") runs *= s.values.size();
    else if (s.values.size() != runs)
      throw ScenarioError(fmt::format("{}: combine = \"zip\" needs lists of one length: '{}' has {} values, '{}' {}",
                                      source_name, swept.front().key, runs, s.key, s.values.size()));
  }
  const int digits = std::max(3, static_cast<int>(std::to_string(runs - 1).size()));
  for (std::size_t k = 0; k < runs; ++k) {
    SweepRun run{k, fmt::format("run_{:0{}d}", k, digits), {}, base};
    // product: the first key varies slowest, the last fastest.
    std::size_t rest = k;
    std::vector<std::size_t> pick(swept.size());
    for (std::size_t s = swept.size(); s-- > 0;) {
      pick[s] = combine == "zip" ? k : rest % swept[s].values.size();
      if (combine == "product") rest /= swept[s].values.size();
    }
    for (std::size_t s = 0; s < swept.size(); ++s) {
      const Value& value = swept[s].values[pick[s]];
      ParameterSet& into = swept[s].stage ? run.scenario.stages[*swept[s].stage] : run.scenario.global;
      into.set(swept[s].spec_key, value);
      run.settings.push_back({swept[s].key, written(value)});
    }
    check_consistency_of(run.scenario, fmt::format("{} ({})", source_name, run.folder));
    plan.runs.push_back(std::move(run));
  }
  return plan;
}

SweepPlan load_sweep(const std::filesystem::path& file) {
  return parse_sweep(detail::read_text_file(file, "sweep file"), file.string(), file.parent_path());
}

}  // namespace creepdem::io
