// One {enum, name} table per enum, for parsing (configs, command lines), printing (logs, status,
// reports) and messages ("must be one of ..."): each name is written once, next to its value.
//
//   inline constexpr EnumName<Color> kColorNames[] = {{Color::kRed, "red"}, {Color::kBlue, "blue"}};
//   enum_name(kColorNames, Color::kRed)          -> "red"
//   parse_enum(kColorNames, "blue", c)           -> true, c = Color::kBlue
//   enum_choices(kColorNames)                    -> "\"red\", \"blue\""
#pragma once

#include <span>
#include <string>
#include <string_view>

namespace radreg {

template <class E>
struct EnumName {
  E value;
  const char* name;
};

/// The name of `v` in `table`, or "?" if it is not in it.
template <class E, std::size_t N>
constexpr const char* enum_name(const EnumName<E> (&table)[N], E v) {
  for (const auto& e : table)
    if (e.value == v) return e.name;
  return "?";
}

/// The value named `s`; false (out untouched) if no entry has that name.
template <class E, std::size_t N>
bool parse_enum(const EnumName<E> (&table)[N], std::string_view s, E& out) {
  for (const auto& e : table)
    if (s == e.name) {
      out = e.value;
      return true;
    }
  return false;
}

/// Every name, quoted and comma-separated, for "must be one of ..." messages.
template <class E, std::size_t N>
std::string enum_choices(const EnumName<E> (&table)[N]) {
  std::string out;
  for (const auto& e : table) {
    if (!out.empty()) out += ", ";
    out += '"';
    out += e.name;
    out += '"';
  }
  return out;
}

}  // namespace radreg
