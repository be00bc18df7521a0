#include "core/hash.h"

namespace fracaleido {

std::string toHex(uint64_t value) {
  static constexpr char kDigits[] = "0123456789abcdef";
  std::string text(16, '0');
  for (int i = 15; i >= 0; --i) {
    text[static_cast<size_t>(i)] = kDigits[value & 0xf];
    value >>= 4;
  }
  return text;
}

}  // namespace fracaleido
