#pragma once
// The shortest text that reads back as the same number (std::to_chars): "0.5", not
// "0.500000", so a value survives a round trip through a file without noise digits.
#include <charconv>
#include <string>

namespace fracaleido {

inline std::string shortestNumber(double value) {
  char text[32];
  const auto [end, error] = std::to_chars(text, text + sizeof text, value);
  return error == std::errc() ? std::string(text, end) : std::to_string(value);
}

inline std::string shortestNumber(float value) {
  char text[32];
  const auto [end, error] = std::to_chars(text, text + sizeof text, value);
  return error == std::errc() ? std::string(text, end) : std::to_string(value);
}

}  // namespace fracaleido
