#pragma once
// A stable 64-bit content hash (FNV-1a). Used as cache keys and as the timeline hash written
// into output metadata; it must never change between builds or machines.
#include <cstdint>
#include <string>
#include <string_view>

namespace fracaleido {

constexpr uint64_t fnv1a64(std::string_view data, uint64_t seed = 0xcbf29ce484222325ull) {
  uint64_t hash = seed;
  for (char c : data) {
    hash ^= static_cast<uint8_t>(c);
    hash *= 0x100000001b3ull;
  }
  return hash;
}

// 16 lowercase hex digits.
std::string toHex(uint64_t value);

}  // namespace fracaleido
