#pragma once
// The shortest text that reads back as the same float (std::to_chars): the exported files'
// numbers, so a value survives a round trip without noise digits.
#include <charconv>
#include <string>

namespace fracaleido::exporting {

inline std::string numberText(float value) {
  char text[32];
  const auto [end, error] = std::to_chars(text, text + sizeof(text), value == 0.0f ? 0.0f : value);
  return error == std::errc() ? std::string(text, end) : std::string("0");
}

}  // namespace fracaleido::exporting
