#pragma once
/// One {value, name} table per enum: the names a config file, a record or a message uses. The
/// name, parse and "allowed" helpers all read the same table, so a name is written once.
#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

namespace foresight {

template <typename E>
struct EnumName {
  E value;
  std::string_view name;
};

template <typename E, size_t N>
using EnumNameTable = std::array<EnumName<E>, N>;

/// The name of `value` ("?" if the table lacks it, which a test of each table rules out).
template <typename E, size_t N>
std::string_view enumName(const EnumNameTable<E, N>& table, E value) {
  for (const EnumName<E>& e : table) {
    if (e.value == value) return e.name;
  }
  return "?";
}

template <typename E, size_t N>
std::optional<E> parseEnumName(const EnumNameTable<E, N>& table, std::string_view name) {
  for (const EnumName<E>& e : table) {
    if (e.name == name) return e.value;
  }
  return std::nullopt;
}

/// "a, b, c": the allowed names, for error messages.
template <typename E, size_t N>
std::string enumNameList(const EnumNameTable<E, N>& table) {
  std::string out;
  for (const EnumName<E>& e : table) {
    if (!out.empty()) out += ", ";
    out += e.name;
  }
  return out;
}

}  // namespace foresight
