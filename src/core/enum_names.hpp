// Settings that take one of a few words are enumerations, parsed once (io) and printed by name. An
// enumeration E lists its words, in the order of its values 0, 1, ..., by specialising EnumNames.
#pragma once
#include <array>
#include <cstddef>
#include <optional>
#include <string_view>

#include <fmt/format.h>

namespace cdem {

template <class E>
struct EnumNames;  // static constexpr std::array<std::string_view, N> names;

template <class E>
concept NamedEnum = requires { EnumNames<E>::names.size(); };

template <NamedEnum E>
constexpr std::string_view enum_name(E e) {
  const auto i = static_cast<std::size_t>(e);
  return i < EnumNames<E>::names.size() ? EnumNames<E>::names[i] : std::string_view("?");
}

template <NamedEnum E>
constexpr std::optional<E> enum_from_name(std::string_view word) {
  for (std::size_t i = 0; i < EnumNames<E>::names.size(); ++i)
    if (EnumNames<E>::names[i] == word) return static_cast<E>(i);
  return std::nullopt;
}

}  // namespace cdem

// fmt prints such an enumeration by its name.
template <cdem::NamedEnum E>
struct fmt::formatter<E> : fmt::formatter<std::string_view> {
  auto format(E e, fmt::format_context& ctx) const { return fmt::formatter<std::string_view>::format(cdem::enum_name(e), ctx); }
};
