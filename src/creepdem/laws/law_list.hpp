#pragma once
// A list of law types, from which a run chooses one by name. Each law type says who it is
// (`name`, `summary`) and which keys it reads (`keys`); the list gives the names, the keys of
// all its laws once each, and a call instantiated for the chosen type (no virtual call per
// contact: the caller's loop is compiled once per law).
#include <array>
#include <cstddef>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <tuple>
#include <type_traits>
#include <vector>

#include "creepdem/laws/law_keys.hpp"

namespace creepdem::laws {

template <typename... Laws>
struct LawList {
  static constexpr std::size_t size = sizeof...(Laws);
  static constexpr std::array<std::string_view, size> names{Laws::name...};
  static constexpr std::array<std::string_view, size> summaries{Laws::summary...};

  // The place of `Law` in the list.
  template <typename Law>
  static constexpr int index_of() {
    constexpr std::array<bool, size> is{std::is_same_v<Law, Laws>...};
    for (std::size_t i = 0; i < size; ++i)
      if (is[i]) return static_cast<int>(i);
    throw std::logic_error("law not in the list");
  }

  static std::optional<int> find(std::string_view name) {
    for (std::size_t i = 0; i < size; ++i)
      if (names[i] == name) return static_cast<int>(i);
    return std::nullopt;
  }

  // Calls visit(std::type_identity<Law>{}) for the law at `index`.
  template <typename Visit>
  static void visit(int index, Visit&& visit) {
    int i = 0;
    const bool found = ((index == i++ ? (visit(std::type_identity<Laws>{}), true) : false) || ...);
    if (!found) throw std::logic_error("law index out of the list");
  }

  // read(std::type_identity<Law>{}) of the law at `index`: a property every law declares.
  template <typename Read>
  static auto property(int index, Read read) {
    using Value = decltype(read(std::type_identity<std::tuple_element_t<0, std::tuple<Laws...>>>{}));
    Value value{};
    visit(index, [&](auto law) { value = read(law); });
    return value;
  }

  // Every key of every law once, in the list's order; a key two laws share (the rate process's
  // T, lambda, n1, dF) is declared alike by both and listed once.
  static std::vector<LawKey> keys() {
    std::vector<LawKey> all;
    const auto add = [&all](const auto& law_keys) {
      for (const LawKey& k : law_keys) {
        bool listed = false;
        for (const LawKey& a : all) listed = listed || a.key == k.key;
        if (!listed) all.push_back(k);
      }
    };
    (add(Laws::keys), ...);
    return all;
  }

  // The names of the laws that read `key`, for its documentation.
  static std::vector<std::string_view> readers(std::string_view key) {
    std::vector<std::string_view> out;
    const auto add = [&](std::string_view name, const auto& law_keys) {
      for (const LawKey& k : law_keys)
        if (k.key == key) {
          out.push_back(name);
          return;
        }
    };
    (add(Laws::name, Laws::keys), ...);
    return out;
  }

  static LawValues defaults() { return LawValues(keys()); }
};

}  // namespace creepdem::laws
