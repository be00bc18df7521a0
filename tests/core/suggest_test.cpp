#include "core/suggest.h"

#include <gtest/gtest.h>
#include <array>

namespace fracaleido {

constexpr std::array<std::string_view, 5> kTopLevel = {"output", "render", "fractal", "camera", "light"};

TEST(Suggest, EditDistanceCountsTranspositionAsOne) {
  EXPECT_EQ(editDistance("light", "light"), 0);
  EXPECT_EQ(editDistance("ligth", "light"), 1);
  EXPECT_EQ(editDistance("lite", "light"), 3);  // insert g, insert h, delete e
  EXPECT_EQ(editDistance("", "abc"), 3);
}

TEST(Suggest, NearestNameFindsPlausibleTypos) {
  EXPECT_EQ(nearestName("ligth", kTopLevel), "light");
  EXPECT_EQ(nearestName("camra", kTopLevel), "camera");
  EXPECT_EQ(nearestName("Fractal", kTopLevel), "fractal");
}

TEST(Suggest, NearestNameRejectsUnrelatedWords) {
  EXPECT_EQ(nearestName("banana", kTopLevel), std::nullopt);
  EXPECT_EQ(nearestName("x", kTopLevel), std::nullopt);
}

TEST(Suggest, DidYouMeanSuffix) {
  EXPECT_EQ(didYouMean("ligth", kTopLevel), " (did you mean 'light'?)");
  EXPECT_EQ(didYouMean("zzzzzz", kTopLevel), "");
}

}  // namespace fracaleido
