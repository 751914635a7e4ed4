#pragma once
// The one registry of contact laws: a contact is a normal law, a tangential law and a
// friction law, each chosen by name. The choice is made once per run; the hot loop is
// instantiated for it (no virtual call per contact).
#include <array>
#include <optional>
#include <string_view>

#include "creepdem/laws/coulomb.hpp"
#include "creepdem/laws/linear_spring.hpp"
#include "creepdem/laws/rate_process.hpp"

namespace creepdem::laws {

enum class NormalLawKind { linear };
enum class TangentialLawKind { linear_incremental };
enum class FrictionLawKind { coulomb, rate_process, rate_process_paper };

template <typename Kind>
struct LawEntry {
  std::string_view name;
  Kind kind;
  std::string_view description;
};

inline constexpr std::array normal_laws = {
    LawEntry<NormalLawKind>{"linear", NormalLawKind::linear, "Fn = kn * overlap (Table 1)"},
};
inline constexpr std::array tangential_laws = {
    LawEntry<TangentialLawKind>{"linear_incremental", TangentialLawKind::linear_incremental,
                                "Fs += -ks * du_s, history rotated into the tangent plane"},
};
inline constexpr std::array friction_laws = {
    LawEntry<FrictionLawKind>{"coulomb", FrictionLawKind::coulomb, "|Fs| <= mu * Fn, constant mu"},
    LawEntry<FrictionLawKind>{"rate_process", FrictionLawKind::rate_process,
                              "Eyring slider: spring in series with slip rate A sinh(|Fs|/(B Fn)), implicit"},
    LawEntry<FrictionLawKind>{"rate_process_paper", FrictionLawKind::rate_process_paper,
                              "paper mode: |Fs| <= mu(sdot) Fn, mu = B asinh(sdot/A) from last step's sdot"},
};

template <typename Table>
constexpr auto find_law(const Table& table, std::string_view name)
    -> std::optional<decltype(table[0].kind)> {
  for (const auto& entry : table)
    if (entry.name == name) return entry.kind;
  return std::nullopt;
}

// Every parameter of every law, resolved for one run.
struct ContactModel {
  LinearNormal normal{1e6};
  LinearTangential tangential{1e6};
  FrictionLawKind friction = FrictionLawKind::coulomb;
  Coulomb coulomb{0.5};
  RateProcessInputs rate_inputs{};   // T, lambda, n1, dF of eq. (1)
  double initial_friction_coefficient = 0.0;  // paper mode: mu before a contact first slides

  // Creep acceleration (stage.rate_time_scale): every contact's slip rate at given forces is
  // this many times eq. (1)'s, so a quasi-static sample follows the same path this many times
  // sooner. 1 outside such stages; multiplying A by 1 changes no bit.
  double rate_time_scale = 1.0;

  RateProcess rate_process() const {
    RateProcess law = RateProcess::from(rate_inputs);
    law.rate_prefactor *= rate_time_scale;
    return law;
  }
  LinearNormal wall_normal{1e6};
  Coulomb wall_friction{0.0};  // walls are frictionless unless set
};

}  // namespace creepdem::laws
