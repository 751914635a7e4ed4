#pragma once
// The one registry of contact laws: a contact is a normal law, a tangential law and a friction
// law, each chosen by name from its list below. A law is one type that says what it is (name,
// summary), which keys it reads, what per-contact data it needs and how it is built; the keys'
// table, `--help-keys`, validation, dispatch and the Python module's key list all come from
// these lists. The choice is made once per run; the hot loop is instantiated for it (no virtual
// call per contact).
//
// A new friction law: a header with its type (as laws/coulomb.hpp) and its kernels
// (apply_friction on one ContactState, apply_friction_lanes over FrictionLanes), one entry in
// FrictionLaws, and its tests.
#include <vector>

#include "creepdem/laws/coulomb.hpp"
#include "creepdem/laws/law_list.hpp"
#include "creepdem/laws/linear_spring.hpp"
#include "creepdem/laws/rate_and_state.hpp"
#include "creepdem/laws/rate_process.hpp"

namespace creepdem::laws {

using NormalLaws = LawList<LinearNormal>;
using TangentialLaws = LawList<LinearTangential>;
using FrictionLaws = LawList<Coulomb, EyringSlider, RateProcessPaper, RateAndState, RateAndStateSlip>;

// The pair loop, the walls and the outputs are written for the one normal and the one
// tangential law; a second of either makes them templates over it, as over the friction law.
static_assert(NormalLaws::size == 1 && TangentialLaws::size == 1);

template <typename Law>
inline constexpr int friction_law_index = FrictionLaws::index_of<Law>();

// The keys of the normal and tangential laws.
inline std::vector<LawKey> contact_spring_keys() {
  std::vector<LawKey> keys = NormalLaws::keys();
  for (const LawKey& k : TangentialLaws::keys()) keys.push_back(k);
  return keys;
}

// Every parameter of every law, resolved for one run.
struct ContactModel {
  LinearNormal normal{1e6};
  LinearTangential tangential{1e6};
  int friction = friction_law_index<Coulomb>;        // the law's place in FrictionLaws
  LawValues friction_values = FrictionLaws::defaults();  // every friction law's keys, stages' changes applied

  // Creep acceleration (stage.rate_time_scale): every contact's slip rate at given forces is
  // this many times eq. (1)'s, so a quasi-static sample follows the same path this many times
  // sooner. 1 outside such stages.
  double rate_time_scale = 1.0;

  LinearNormal wall_normal{1e6};
  Coulomb wall_friction{0.0};  // walls are frictionless unless set
};

// Calls use(law) with the model's friction law built for this step.
template <typename Use>
void with_friction_law(const ContactModel& model, Use&& use) {
  FrictionLaws::visit(model.friction, [&]<typename Law>(std::type_identity<Law>) {
    use(Law::from(model.friction_values, model.rate_time_scale));
  });
}

// A property every friction law declares, of the model's law.
template <typename Read>
auto friction_law_property(const ContactModel& model, Read read) {
  return FrictionLaws::property(model.friction, read);
}

inline bool thermally_activated(const ContactModel& model) {
  return friction_law_property(model, []<typename Law>(std::type_identity<Law>) { return Law::thermally_activated; });
}

inline std::string_view friction_memory_column(const ContactModel& model) {
  return friction_law_property(model, []<typename Law>(std::type_identity<Law>) { return Law::memory_column; });
}

inline std::string friction_log_line(const ContactModel& model) {
  return friction_law_property(
      model, [&]<typename Law>(std::type_identity<Law>) { return Law::log_line(model.friction_values); });
}

}  // namespace creepdem::laws
