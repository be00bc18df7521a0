// The AOV table (core/aovs.h): its rows' channels, and docs/shading.md's table made from it.
#include "core/aovs.h"

#include "../doc_table.h"

#include <gtest/gtest.h>

#include <set>
#include <string>

namespace fracaleido {
namespace {

TEST(Aovs, ChannelNamesAreUniqueAndNoneIsTheColours) {
  std::set<std::string_view> channels = {"R", "G", "B", "A"};
  size_t count = channels.size();
  for (const Aov& row : kAovs)
    for (int c = 0; c < row.components(); ++c) {
      channels.insert(row.channels[size_t(c)]);
      EXPECT_EQ(channels.size(), ++count) << row.channels[size_t(c)] << " twice";
    }
}

TEST(Aovs, NamedRowsAreFoundByName) {
  EXPECT_EQ(kAovs[aov::kDepth].name, "Z");
  EXPECT_EQ(kAovs[aov::kNormal].channels[2], "N.Z");
  EXPECT_EQ(kAovs[aov::kTrap].precision, AovPrecision::Float);
  EXPECT_EQ(kAovs[aov::kTrap].samples, AovSamples::FrontMost);
  EXPECT_FALSE(kAovs[aov::kNormal].color);  // a direction: never converted to the working space
  EXPECT_TRUE(kAovs[aov::kAlbedo].color);
  EXPECT_EQ(kAovs[aov::kPosition].channels[2], "P.Z");
  EXPECT_EQ(kAovs[aov::kPosition].precision, AovPrecision::Float);
  EXPECT_EQ(kAovs[aov::kPosition].samples, AovSamples::FrontMost);
  EXPECT_FALSE(kAovs[aov::kPosition].color);  // a position: never converted to the working space
}

// docs/shading.md's AOV table is the one the table makes: a new or changed AOV cannot leave
// the documentation behind.
TEST(Aovs, DocumentationTableIsTheAovTable) {
  EXPECT_TRUE(testing::docsHoldTable("shading.md", aovTableMarkdown(), "fracaleido::aovTableMarkdown()"));
}

}  // namespace
}  // namespace fracaleido
