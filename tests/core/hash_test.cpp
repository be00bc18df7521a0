#include "core/hash.h"

#include <gtest/gtest.h>

namespace fracaleido {

// Reference values of 64-bit FNV-1a (the hash must never change: it names cache files).
TEST(Hash, Fnv1a64KnownVectors) {
  EXPECT_EQ(fnv1a64(""), 0xcbf29ce484222325ull);
  EXPECT_EQ(fnv1a64("a"), 0xaf63dc4c8601ec8cull);
  EXPECT_EQ(fnv1a64("foobar"), 0x85944171f73967e8ull);
}

TEST(Hash, ToHexIsSixteenLowercaseDigits) {
  EXPECT_EQ(toHex(0), "0000000000000000");
  EXPECT_EQ(toHex(0xaf63dc4c8601ec8cull), "af63dc4c8601ec8c");
}

}  // namespace fracaleido
