#pragma once
// The message a scenario's text is refused with ("" where it parses).
#include <string>

#include "creepdem/io/scenario.hpp"

namespace creepdem::test {

inline std::string scenario_error(const std::string& toml) {
  try {
    io::parse_scenario(toml, "test.toml", ".");
  } catch (const io::ScenarioError& e) {
    return e.what();
  }
  return "";
}

}  // namespace creepdem::test
