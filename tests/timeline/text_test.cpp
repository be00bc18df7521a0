// Times and numbers as a timeline (and --time) writes them.
#include <gtest/gtest.h>

#include "timeline/text.h"
#include "timeline/timeline.h"

namespace fracaleido::timeline {
namespace {

TEST(TimelineText, ParseTimeSecondsAcceptsSecondsWithOrWithoutUnit) {
  EXPECT_EQ(parseTimeSeconds("2.5s"), 2.5);
  EXPECT_EQ(parseTimeSeconds("2.5"), 2.5);
  EXPECT_EQ(parseTimeSeconds("0"), 0.0);
  EXPECT_EQ(parseTimeSeconds("0s"), 0.0);
  EXPECT_EQ(parseTimeSeconds("10s"), 10.0);
  EXPECT_EQ(parseTimeSeconds(".5s"), 0.5);
  EXPECT_EQ(parseTimeSeconds("1e1s"), 10.0);
  EXPECT_FALSE(std::signbit(*parseTimeSeconds("-0")));  // reads as 0, not -0
}

TEST(TimelineText, ParseTimeSecondsRejectsEverythingElse) {
  for (const char* bad : {"1.5 s", " 2.5", "2.5s ", "-1s", "-0.5", "abc", "", "s", "2.5ms", "2.5S", "1:30", "nan",
                          "inf", ".inf", "1e400", "2.5ss", "0x10", "1,5"})
    EXPECT_EQ(parseTimeSeconds(bad), std::nullopt) << "'" << bad << "'";
}

TEST(TimelineText, NumberGrammarIsYamlCoreDecimals) {
  using detail::classifyNumber;
  using detail::NumberText;
  for (const char* finite : {"0", "-3", "+2", "2.5", ".5", "5.", "1e3", "1E-3", "-1.5e+2", "007"})
    EXPECT_EQ(classifyNumber(finite), NumberText::Finite) << finite;
  for (const char* nonFinite : {".nan", ".NaN", ".inf", "-.inf", "+.Inf", "1e400", "nan", "inf"})
    EXPECT_EQ(classifyNumber(nonFinite), NumberText::NonFinite) << nonFinite;
  for (const char* text : {"", ".", "e3", "1e", "1.2.3", "0x1f", "1_000", "one", "--1", "1 ", "true"})
    EXPECT_EQ(classifyNumber(text), NumberText::NotANumber) << text;
}

TEST(TimelineText, NumbersPrintShortest) {
  EXPECT_EQ(detail::formatNumber(2.0), "2");
  EXPECT_EQ(detail::formatNumber(0.1f), "0.1");
  EXPECT_EQ(detail::formatNumber(-0.25), "-0.25");
  EXPECT_EQ(detail::formatVector({0, -1, 0.5f}), "[0, -1, 0.5]");
}

}  // namespace
}  // namespace fracaleido::timeline
