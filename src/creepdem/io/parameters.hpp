#pragma once
// Every scenario key in one place: type, unit, default, allowed range and a one-line
// description. Validation and `creepdem --help-keys` both come from this table.
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace creepdem::io {

enum class ValueType { real, integer, boolean, text, choice };

using Value = std::variant<double, long, bool, std::string>;

struct KeySpec {
  std::string key;                  // "section.name"; stage keys are "stage.name"
  ValueType type;
  std::string unit;                 // SI unit, "-" for dimensionless
  std::optional<Value> default_value;  // none: derived at run time, see default_note
  std::string default_note;         // how a missing default is derived
  double min = -1e308, max = 1e308; // numeric range
  bool min_exclusive = false;       // range is (min, max] instead of [min, max]
  std::vector<std::string> choices; // for ValueType::choice
  std::string description;
};

// The registry, in display order.
const std::vector<KeySpec>& key_specs();
const KeySpec* find_key(std::string_view key);

// Human-readable form of a spec's allowed values ("> 0", "[0, 1]", "one of: a, b").
std::string allowed_values(const KeySpec& spec);
std::string format_value(const Value& value);

// A bad scenario: the message names the key, the value and what is allowed.
struct ScenarioError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Checks a value against its spec; throws ScenarioError naming `where` on failure.
void validate(const KeySpec& spec, const Value& value, std::string_view where);

// Resolved values for one section (global keys, or one stage): every spec'd key with a
// default is present; keys without one are present only when given.
class ParameterSet {
 public:
  void set(const std::string& key, Value value) { values_[key] = std::move(value); }
  bool has(std::string_view key) const { return values_.find(std::string(key)) != values_.end(); }
  double real(std::string_view key) const;
  long integer(std::string_view key) const;
  bool boolean(std::string_view key) const;
  const std::string& text(std::string_view key) const;
  std::optional<double> optional_real(std::string_view key) const {
    return has(key) ? std::optional<double>(real(key)) : std::nullopt;
  }
  const std::map<std::string, Value>& values() const { return values_; }

 private:
  const Value& at(std::string_view key) const;
  std::map<std::string, Value> values_;
};

// Prints the registry as a table for --help-keys.
std::string describe_keys();
// The same as Markdown tables, one a section (docs/keys.md).
std::string describe_keys_markdown();

}  // namespace creepdem::io
