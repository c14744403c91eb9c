#pragma once
/// \file enum_names.hpp
/// Name tables of enums: the text a mode is written as in task files, `config.resolved.yaml`,
/// `dynopt describe` and messages. An enum gets its table next to its declaration, so every
/// module (the config reader, a solver that passes the name on, a report) uses the same names:
/// ```
/// enum class Side { Initial, Final };
/// template <>
/// struct EnumNames<Side> {
///   static constexpr std::array<std::pair<Side, std::string_view>, 2> names{
///       {{Side::Initial, "initial"}, {Side::Final, "final"}}};
/// };
/// ```
#include <array>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

namespace dynopt {

/// Name table of an enum; specialise with
/// `static constexpr std::array<std::pair<E, std::string_view>, N> names{{...}};`.
template <class E>
struct EnumNames;
template <class E>
concept NamedEnum = std::is_enum_v<E> && requires {
  EnumNames<E>::names;
};

/// The name of `e` ("?" for a value missing from the table).
template <class E>
requires NamedEnum<E> std::string_view enumName(E e) {
  for (const auto& [v, n] : EnumNames<E>::names)
    if (v == e) return n;
  return "?";
}
/// Every name, in table order.
template <class E>
requires NamedEnum<E> std::vector<std::string> enumNames() {
  std::vector<std::string> out;
  for (const auto& [v, n] : EnumNames<E>::names) out.emplace_back(n);
  return out;
}

}  // namespace dynopt
