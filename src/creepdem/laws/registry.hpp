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
// FrictionLaws, and its tests. A new normal or tangential law: a header with its type and
// kernels (as laws/hertz_mindlin.hpp), one entry in its list, and its tests; a rolling law
// likewise (laws/rolling.hpp).
#include <fmt/format.h>

#include <algorithm>
#include <optional>
#include <type_traits>
#include <vector>

#include "creepdem/laws/coulomb.hpp"
#include "creepdem/laws/hertz_mindlin.hpp"
#include "creepdem/laws/law_list.hpp"
#include "creepdem/laws/linear_spring.hpp"
#include "creepdem/laws/rate_and_state.hpp"
#include "creepdem/laws/rate_process.hpp"
#include "creepdem/laws/rolling.hpp"

namespace creepdem::laws {

using NormalLaws = LawList<LinearNormal, HertzNormal>;
using TangentialLaws = LawList<LinearTangential, MindlinTangential>;
using FrictionLaws = LawList<Coulomb, EyringSlider, RateProcessPaper, RateAndState, RateAndStateSlip>;
using RollingLaws = LawList<NoRolling, ElasticPlasticRolling, ElasticPlasticTwisting>;

template <typename Law>
inline constexpr int friction_law_index = FrictionLaws::index_of<Law>();

// The keys of the normal and tangential laws, each once (Hertz and Mindlin share theirs).
inline std::vector<LawKey> contact_spring_keys() {
  std::vector<LawKey> keys = NormalLaws::keys();
  for (const LawKey& k : TangentialLaws::keys())
    if (std::none_of(keys.begin(), keys.end(), [&](const LawKey& a) { return a.key == k.key; })) keys.push_back(k);
  return keys;
}

// The normal and tangential laws that read `key`.
inline std::vector<std::string_view> spring_key_readers(std::string_view key) {
  std::vector<std::string_view> readers = NormalLaws::readers(key);
  for (std::string_view name : TangentialLaws::readers(key)) readers.push_back(name);
  return readers;
}

// Every parameter of every law, resolved for one run.
struct ContactModel {
  int normal = NormalLaws::index_of<LinearNormal>();          // the law's place in NormalLaws
  int tangential = TangentialLaws::index_of<LinearTangential>();  // in TangentialLaws
  LawValues spring_values{contact_spring_keys()};             // the normal and tangential laws' keys
  WallMaterial wall;  // the walls' springs where they differ from the grains' (contact.wall_*)
  int friction = friction_law_index<Coulomb>;            // the law's place in FrictionLaws
  LawValues friction_values = FrictionLaws::defaults();  // every friction law's keys, stages' changes applied

  // The walls' friction law (contact.wall_friction_law): Coulomb of its own coefficient, or a
  // law of the list with the grains' keys.
  int wall_friction = friction_law_index<Coulomb>;
  double wall_friction_coefficient = 0.0;  // mu of Coulomb walls (0: frictionless)

  int rolling = RollingLaws::index_of<NoRolling>();     // the law's place in RollingLaws
  LawValues rolling_values = RollingLaws::defaults();  // the rolling laws' keys
};

// A run's springs: the normal and tangential laws of sphere pairs and of sphere-wall contacts.
template <typename Normal, typename Tangential>
struct SpringLaws {
  Normal normal;
  Normal wall_normal;
  Tangential tangential;
  Tangential wall_tangential;
};

// The springs, the friction law and the rolling law of sphere pairs: what the pair loop is
// compiled for.
template <typename Normal, typename Tangential, typename Friction, typename Rolling>
struct ContactLaws : SpringLaws<Normal, Tangential> {
  Friction friction;
  Rolling rolling;
};

// A run's rolling law, of sphere pairs and of sphere-wall contacts.
template <typename Rolling>
struct RollingResistance {
  Rolling pairs;
  Rolling walls;
};

// Calls use(resistance) with the model's RollingResistance.
template <typename Use>
void with_rolling(const ContactModel& model, Use&& use) {
  RollingLaws::visit(model.rolling, [&]<typename Rolling>(std::type_identity<Rolling>) {
    const Rolling pairs = Rolling::from(model.rolling_values);
    use(RollingResistance<Rolling>{pairs, Rolling::for_walls(pairs, model.rolling_values)});
  });
}

// True where the model's rolling law keeps a history per contact.
inline bool rolls(const ContactModel& model) {
  return RollingLaws::property(model.rolling, []<typename Law>(std::type_identity<Law>) { return Law::active; });
}

// Calls use(springs) with the model's SpringLaws.
template <typename Use>
void with_springs(const ContactModel& model, Use&& use) {
  NormalLaws::visit(model.normal, [&]<typename Normal>(std::type_identity<Normal>) {
    TangentialLaws::visit(model.tangential, [&]<typename Tangential>(std::type_identity<Tangential>) {
      const LawValues& values = model.spring_values;
      const Normal normal = Normal::from(values);
      const Tangential tangential = Tangential::from(values);
      use(SpringLaws<Normal, Tangential>{normal, Normal::for_walls(normal, values, model.wall), tangential,
                                         Tangential::for_walls(tangential, values, model.wall)});
    });
  });
}

// The largest stiffness a contact of spheres of radius at most `largest_radius` reaches (N/m),
// which limits the time step: a pair's R* is at most half the radius, a wall contact's the radius.
inline double largest_stiffness(const ContactModel& model, double largest_radius) {
  double k = 0.0;
  with_springs(model, [&](const auto& s) {
    const double pair_normal = s.normal.largest_stiffness(0.5 * largest_radius);
    const double wall_normal = s.wall_normal.largest_stiffness(largest_radius);
    k = std::max({pair_normal, wall_normal, s.tangential.largest_stiffness(0.5 * largest_radius),
                  s.wall_tangential.largest_stiffness(largest_radius)});
    with_rolling(model, [&](const auto& rolling) {
      k = std::max({k, rolling.pairs.largest_stiffness(pair_normal), rolling.walls.largest_stiffness(wall_normal)});
    });
  });
  return k;
}

// The laws are built for each step from the model and the running stage's creep acceleration
// (stage.rate_time_scale): every rate-process contact's slip rate at given forces is
// `rate_time_scale` times eq. (1)'s, so a quasi-static sample follows the same path that many
// times sooner (1 outside accelerated stages). The model itself is never accelerated.

// Calls use(law) with the model's friction law of sphere pairs.
template <typename Use>
void with_friction_law(const ContactModel& model, double rate_time_scale, Use&& use) {
  FrictionLaws::visit(model.friction, [&]<typename Law>(std::type_identity<Law>) {
    use(Law::from(model.friction_values, rate_time_scale));
  });
}

// Calls use(law) with the model's friction law of sphere-wall contacts.
template <typename Use>
void with_wall_friction_law(const ContactModel& model, double rate_time_scale, Use&& use) {
  FrictionLaws::visit(model.wall_friction, [&]<typename Law>(std::type_identity<Law>) {
    if constexpr (std::is_same_v<Law, Coulomb>)
      use(Coulomb{model.wall_friction_coefficient});
    else
      use(Law::from(model.friction_values, rate_time_scale));
  });
}

// True where sphere-wall contacts carry a shear force.
inline bool frictional_walls(const ContactModel& model) {
  return model.wall_friction != friction_law_index<Coulomb> || model.wall_friction_coefficient > 0.0;
}

// Calls use(laws) with the model's ContactLaws of sphere pairs.
template <typename Use>
void with_contact_laws(const ContactModel& model, double rate_time_scale, Use&& use) {
  with_springs(model, [&]<typename Normal, typename Tangential>(const SpringLaws<Normal, Tangential>& springs) {
    with_friction_law(model, rate_time_scale, [&]<typename Friction>(const Friction& friction) {
      with_rolling(model, [&]<typename Rolling>(const RollingResistance<Rolling>& rolling) {
        use(ContactLaws<Normal, Tangential, Friction, Rolling>{springs, friction, rolling.pairs});
      });
    });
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

// The overlap (a fraction of R*) the time step was chosen for, where a spring stiffens with the
// overlap; none for springs of constant stiffness.
inline std::optional<double> design_overlap_ratio(const ContactModel& model) {
  const auto stiffens = []<typename Law>(std::type_identity<Law>) { return Law::stiffens; };
  if (!NormalLaws::property(model.normal, stiffens) && !TangentialLaws::property(model.tangential, stiffens))
    return std::nullopt;
  return model.spring_values.real("contact.design_overlap_ratio");
}

// The run log's lines of the springs and of the friction law.
inline std::string spring_log_line(const ContactModel& model) {
  const auto line = [&]<typename Law>(std::type_identity<Law>) { return Law::log_line(model.spring_values); };
  return NormalLaws::property(model.normal, line) + TangentialLaws::property(model.tangential, line);
}

inline std::string rolling_log_line(const ContactModel& model) {
  return RollingLaws::property(
      model.rolling, [&]<typename Law>(std::type_identity<Law>) { return Law::log_line(model.rolling_values); });
}

inline std::string friction_log_line(const ContactModel& model) {
  return friction_law_property(
      model, [&]<typename Law>(std::type_identity<Law>) { return Law::log_line(model.friction_values); });
}

inline std::string wall_friction_log_line(const ContactModel& model) {
  if (!frictional_walls(model)) return "walls: frictionless\n";
  if (model.wall_friction == friction_law_index<Coulomb>)
    return fmt::format("walls: Coulomb friction, mu = {}\n", model.wall_friction_coefficient);
  const auto name = FrictionLaws::property(model.wall_friction,
                                           []<typename Law>(std::type_identity<Law>) { return Law::name; });
  return fmt::format("walls: friction law \"{}\" with the grains' keys\n", name);
}

}  // namespace creepdem::laws
