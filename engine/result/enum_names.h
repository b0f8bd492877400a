// Text back to a value for the enums whose text the store holds (RunStatus,
// StartOrigin, ValidationKind): each has a Name function and a list of all
// its values; ParseName inverts the one over the other.
#pragma once

#include <cstddef>
#include <optional>
#include <string>

namespace jumpsweep {

// The value of `all` whose name(value) is `text`; nullopt when none is.
template <typename E, std::size_t N>
std::optional<E> ParseName(const std::string& text, const E (&all)[N], const char* (*name)(E)) {
  for (E e : all) {
    if (text == name(e)) return e;
  }
  return std::nullopt;
}

}  // namespace jumpsweep
