#pragma once
// TOML leaves read as scenario values (scenario files and sweep files): their place for error
// messages, and their conversion to a key's type. Included by io's sources only (toml++ is
// private to the library).
#include <fmt/format.h>

#include <filesystem>
#include <string>
#include <string_view>
#include <toml++/toml.h>

#include "creepdem/io/atomic_file.hpp"
#include "creepdem/io/parameters.hpp"

namespace creepdem::io::detail {

inline std::string location(std::string_view source, const toml::node& node) {
  const auto& begin = node.source().begin;
  return begin.line > 0 ? fmt::format("{}:{}", source, begin.line) : std::string(source);
}

inline std::string toml_type_name(const toml::node& node) {
  switch (node.type()) {
    case toml::node_type::table: return "a table";
    case toml::node_type::array: return "an array";
    case toml::node_type::string: return "a string";
    case toml::node_type::integer: return "an integer";
    case toml::node_type::floating_point: return "a number";
    case toml::node_type::boolean: return "a boolean";
    default: return "a date or time";
  }
}

// Converts a TOML leaf to the spec's type; integers are accepted where reals are expected.
inline Value to_value(const KeySpec& spec, const toml::node& node, const std::string& where) {
  auto mismatch = [&]() {
    return ScenarioError(fmt::format("{}: key '{}' is {}, expected {}{}", where, spec.key, toml_type_name(node),
                                     allowed_values(spec), spec.unit == "-" ? "" : fmt::format(" ({})", spec.unit)));
  };
  switch (spec.type) {
    case ValueType::real:
      if (auto v = node.as_floating_point()) return v->get();
      if (auto v = node.as_integer()) return static_cast<double>(v->get());
      throw mismatch();
    case ValueType::integer:
      if (auto v = node.as_integer()) return static_cast<long>(v->get());
      throw mismatch();
    case ValueType::boolean:
      if (auto v = node.as_boolean()) return v->get();
      throw mismatch();
    case ValueType::text:
    case ValueType::choice:
      if (auto v = node.as_string()) return v->get();
      throw mismatch();
  }
  throw mismatch();
}

// Parses TOML text; a syntax error becomes a ScenarioError naming the source and the line.
inline toml::table parse_toml(std::string_view text, std::string_view source_name) {
  try {
    return toml::parse(text, source_name);
  } catch (const toml::parse_error& e) {
    throw ScenarioError(fmt::format("{}:{}: TOML syntax error: {}", source_name, e.source().begin.line, e.description()));
  }
}

// A file's text; `what` names it in the error if it cannot be read ("scenario file").
inline std::string read_text_file(const std::filesystem::path& file, std::string_view what) {
  std::optional<std::string> text = read_whole_file(file);
  if (!text) throw ScenarioError(fmt::format("cannot read {} '{}'", what, file.string()));
  return std::move(*text);
}

}  // namespace creepdem::io::detail
