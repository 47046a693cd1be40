// An enum's one string table: `names[i]` spells enumerator i, in files, scenario keys and
// messages alike. These two functions are the only way between the two, so a new enumerator adds
// one name and nothing else.
#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <string_view>

namespace formsim {

template <class E, std::size_t N>
constexpr std::string_view enumName(const std::array<std::string_view, N>& names, E e) {
  return names[static_cast<std::size_t>(e)];
}

/// The enumerator spelled `text`, or nullopt when none is.
template <class E, std::size_t N>
constexpr std::optional<E> parseEnum(const std::array<std::string_view, N>& names,
                                     std::string_view text) {
  for (std::size_t i = 0; i < N; ++i)
    if (names[i] == text) return static_cast<E>(i);
  return std::nullopt;
}

}  // namespace formsim
