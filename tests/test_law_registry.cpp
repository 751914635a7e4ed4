// The law lists drive the key registry, the scenario's validation and the contact model: a law
// added to a list is reachable by name and by its keys with no other edit.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "creepdem/io/parameters.hpp"
#include "creepdem/io/scenario.hpp"
#include "creepdem/laws/registry.hpp"
#include "creepdem/protocol/run.hpp"

namespace creepdem {
namespace {

template <typename List>
void expect_choice_lists(const std::string& key) {
  const io::KeySpec* spec = io::find_key(key);
  ASSERT_NE(spec, nullptr) << key;
  ASSERT_EQ(spec->choices.size(), List::size) << key;
  for (std::size_t i = 0; i < List::size; ++i) EXPECT_EQ(spec->choices[i], List::names[i]);
  EXPECT_EQ(std::get<std::string>(*spec->default_value), List::names[0]);
}

TEST(LawRegistry, EachListIsTheChoiceOfItsKey) {
  expect_choice_lists<laws::NormalLaws>("contact.normal_law");
  expect_choice_lists<laws::TangentialLaws>("contact.tangential_law");
  expect_choice_lists<laws::FrictionLaws>("contact.friction_law");
}

TEST(LawRegistry, EveryLawKeyIsRegisteredOnceAsTheLawDeclaresIt) {
  std::vector<laws::LawKey> all = laws::FrictionLaws::keys();
  for (const laws::LawKey& k : laws::contact_spring_keys()) all.push_back(k);
  for (const laws::LawKey& k : all) {
    const auto listed = std::count_if(io::key_specs().begin(), io::key_specs().end(),
                                      [&](const io::KeySpec& s) { return s.key == k.key; });
    EXPECT_EQ(listed, 1) << k.key;
    const io::KeySpec* spec = io::find_key(k.key);
    ASSERT_NE(spec, nullptr) << k.key;
    EXPECT_EQ(spec->unit, k.unit) << k.key;
    EXPECT_EQ(std::get<double>(*spec->default_value), k.default_value) << k.key;
    EXPECT_EQ(spec->min, k.min) << k.key;
    EXPECT_EQ(spec->min_exclusive, k.min_exclusive) << k.key;
    EXPECT_NE(spec->description.find(k.doc), std::string::npos) << k.key;
  }
}

// A key two laws read is declared alike by both: the registry can list it once.
TEST(LawRegistry, SharedKeysAreDeclaredAlike) {
  for (std::size_t a = 0; a < laws::FrictionLaws::size; ++a)
    laws::FrictionLaws::visit(static_cast<int>(a), [&]<typename A>(std::type_identity<A>) {
      for (const laws::LawKey& ka : A::keys)
        for (const laws::LawKey& kb : laws::FrictionLaws::keys())
          if (ka.key == kb.key) {
            EXPECT_EQ(ka.unit, kb.unit) << ka.key;
            EXPECT_EQ(ka.default_value, kb.default_value) << ka.key;
            EXPECT_EQ(ka.min, kb.min) << ka.key;
            EXPECT_EQ(ka.max, kb.max) << ka.key;
            EXPECT_EQ(ka.doc, kb.doc) << ka.key;
          }
    });
}

// Each friction law chosen by name, each of its keys given a value other than its default: the
// model holds that law and those values.
TEST(LawRegistry, ScenarioKeysReachEveryFrictionLaw) {
  for (std::size_t i = 0; i < laws::FrictionLaws::size; ++i)
    laws::FrictionLaws::visit(static_cast<int>(i), [&]<typename Law>(std::type_identity<Law>) {
      std::string text = "[contact]\nfriction_law = \"" + std::string(Law::name) + "\"\n";
      for (const laws::LawKey& k : Law::keys) {
        const double value = k.default_value > 0.0 ? 0.75 * k.default_value : 0.25;
        text += fmt::format("{} = {:.17g}\n", k.key.substr(k.key.find('.') + 1), value);
      }
      const io::Scenario s = io::parse_scenario(text, std::string(Law::name), ".");
      const laws::ContactModel model = contact_model_from(s.global);
      EXPECT_EQ(model.friction, static_cast<int>(i));
      for (const laws::LawKey& k : Law::keys) {
        const double value = k.default_value > 0.0 ? 0.75 * k.default_value : 0.25;
        EXPECT_DOUBLE_EQ(model.friction_values.real(k.key), value) << Law::name << " " << k.key;
      }
      EXPECT_NO_THROW(Law::from(model.friction_values, 1.0));
    });
}

// stage.rate_time_scale is accepted with the laws that declare themselves accelerable, and
// refused, naming them, with the others.
TEST(LawRegistry, AccelerationFollowsWhatEachLawDeclares) {
  for (std::string_view name : laws::FrictionLaws::names) {
    bool accelerable = false;
    laws::FrictionLaws::visit(*laws::FrictionLaws::find(name),
                              [&]<typename Law>(std::type_identity<Law>) { accelerable = Law::accelerable; });
    const std::string text =
        "[contact]\nfriction_law = \"" + std::string(name) + "\"\n[[stage]]\nrate_time_scale = 10\n";
    if (accelerable) {
      EXPECT_NO_THROW(io::parse_scenario(text, "t", ".")) << name;
    } else {
      try {
        io::parse_scenario(text, "t", ".");
        ADD_FAILURE() << name << " accepted stage.rate_time_scale";
      } catch (const io::ScenarioError& e) {
        EXPECT_NE(std::string(e.what()).find("\"rate_process\""), std::string::npos) << e.what();
      }
    }
  }
}

TEST(LawRegistry, AKeyNoLawDeclaresIsRefused) {
  laws::LawValues values = laws::FrictionLaws::defaults();
  EXPECT_THROW(values.set("contact.no_such_key", 1.0), std::logic_error);
  EXPECT_THROW((void)values.real("contact.no_such_key"), std::logic_error);
  EXPECT_THROW(laws::FrictionLaws::visit(static_cast<int>(laws::FrictionLaws::size), [](auto) {}), std::logic_error);
}

}  // namespace
}  // namespace creepdem
