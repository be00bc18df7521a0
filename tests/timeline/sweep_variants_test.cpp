// The variants each mode gives: counts, order, values and the text they are written with.
#include <gtest/gtest.h>

#include <random>

#include "timeline/sweep_variants.h"

namespace fracaleido::timeline {
namespace {

SweepFile parse(const std::string& text) { return parseSweepFile("timeline: t.yaml\n" + text, "S.yaml", "."); }

// Each variant's values as manifest.csv writes them, "a|b".
std::vector<std::string> rows(const std::vector<SweepVariant>& variants) {
  std::vector<std::string> out;
  for (const SweepVariant& v : variants) {
    std::string row;
    for (size_t a = 0; a < v.values.size(); ++a) row += (a ? "|" : "") + sweepValueCsv(v.values[a]);
    out.push_back(row);
  }
  return out;
}

TEST(SweepVariants, ProductVariesTheLastAxisFastest) {
  const std::vector<SweepVariant> variants =
      sweepVariants(parse("axes:\n  - {param: fractal.scale, values: [1.8, 2.0, 2.2]}\n"
                          "  - {param: r, range: {from: 0.1, to: 0.4, steps: 2}}\n"));
  ASSERT_EQ(variants.size(), 6u);
  EXPECT_EQ(rows(variants), (std::vector<std::string>{"1.8|0.1", "1.8|0.4", "2|0.1", "2|0.4", "2.2|0.1", "2.2|0.4"}));
  for (int i = 0; i < 6; ++i) EXPECT_EQ(variants[static_cast<size_t>(i)].index, i);
  // Single precision, as the timeline holds it.
  EXPECT_EQ(variants[0].values[0][0], static_cast<double>(1.8f));
}

TEST(SweepVariants, ThreeAxesNestInTheOrderListed) {
  const std::vector<SweepVariant> variants =
      sweepVariants(parse("axes:\n  - {param: a, values: [1, 2]}\n  - {param: b, values: [3]}\n"
                          "  - {param: c, values: [5, 6, 7]}\n"));
  EXPECT_EQ(rows(variants), (std::vector<std::string>{"1|3|5", "1|3|6", "1|3|7", "2|3|5", "2|3|6", "2|3|7"}));
}

TEST(SweepVariants, RangesLinearLogAndVector) {
  const SweepFile sweep = parse(
      "axes:\n  - {param: a, range: {from: 0.1, to: 0.4, steps: 4}}\n"
      "  - {param: b, range: {from: 1, to: 100, steps: 3, log: true}}\n"
      "  - {param: c, range: {from: [0, 0, 4], to: [1, 0, 8], steps: 3}}\n"
      "  - {param: d, range: {from: 7, to: 9, steps: 1}}\n");
  const auto text = [&](size_t axis) {
    std::vector<std::string> out;
    for (const SweepValue& v : axisValues(sweep.axes[axis])) out.push_back(sweepValueYaml(v));
    return out;
  };
  EXPECT_EQ(text(0), (std::vector<std::string>{"0.1", "0.2", "0.3", "0.4"}));
  EXPECT_EQ(text(1), (std::vector<std::string>{"1", "10", "100"}));
  EXPECT_EQ(text(2), (std::vector<std::string>{"[0, 0, 4]", "[0.5, 0, 6]", "[1, 0, 8]"}));
  EXPECT_EQ(text(3), (std::vector<std::string>{"7"})) << "steps: 1 gives from";
  EXPECT_EQ(sweepVariants(sweep).size(), 4u * 3u * 3u * 1u);
  EXPECT_EQ(sweepValueCsv(axisValues(sweep.axes[2])[1]), "0.5 0 6");
  EXPECT_EQ(sweepValueJson(axisValues(sweep.axes[2])[1]), "[0.5, 0, 6]");
}

TEST(SweepVariants, ZipPairsTheIthValues) {
  const std::vector<SweepVariant> variants =
      sweepVariants(parse("mode: zip\naxes:\n  - {param: a, values: [1, 2, 3]}\n"
                          "  - {param: n, values: [[1, 0, 0], [0, 1, 0], [0, 0, 1]]}\n"
                          "  - {param: c, range: {from: 0, to: 1, steps: 3}}\n"));
  EXPECT_EQ(rows(variants), (std::vector<std::string>{"1|1 0 0|0", "2|0 1 0|0.5", "3|0 0 1|1"}));
}

TEST(SweepVariants, RandomIsSeededAndStaysInRange) {
  const std::string axes =
      "axes:\n  - {param: a, range: {from: 1.5, to: 2.5}}\n"
      "  - {param: b, range: {from: 0.01, to: 1, log: true}}\n"
      "  - {param: c, values: [10, 20, 30]}\n"
      "  - {param: d, range: {from: [0, 0, 0], to: [1, 2, 4]}}\n";
  const std::vector<SweepVariant> variants = sweepVariants(parse("mode: random\ncount: 200\nseed: 7\n" + axes));
  ASSERT_EQ(variants.size(), 200u);
  int seen[3] = {};
  for (const SweepVariant& v : variants) {
    EXPECT_GE(v.values[0][0], 1.5);
    EXPECT_LE(v.values[0][0], 2.5);
    EXPECT_GE(v.values[1][0], 0.01f);
    EXPECT_LE(v.values[1][0], 1.0);
    ++seen[static_cast<int>(v.values[2][0]) / 10 - 1];
    // One u per vector: the point lies on the segment from..to.
    EXPECT_NEAR(v.values[3][1], 2 * v.values[3][0], 1e-6);
    EXPECT_NEAR(v.values[3][2], 4 * v.values[3][0], 1e-6);
  }
  for (const int count : seen) EXPECT_GT(count, 40) << "every value is drawn";
  int belowTenth = 0;  // log-uniform over 0.01..1: half the draws below 0.1
  for (const SweepVariant& v : variants) belowTenth += v.values[1][0] < 0.1 ? 1 : 0;
  EXPECT_NEAR(belowTenth, 100, 25);

  // The same seed gives the same variants; another seed others.
  EXPECT_EQ(rows(sweepVariants(parse("mode: random\ncount: 200\nseed: 7\n" + axes))), rows(variants));
  EXPECT_NE(rows(sweepVariants(parse("mode: random\ncount: 200\nseed: 8\n" + axes))), rows(variants));
}

// Pinned: mt19937_64 is specified exactly by the standard and u is our own mapping of its
// output, so these are the numbers on every platform (a change here changes users' sweeps).
TEST(SweepVariants, RandomValuesArePinned) {
  const std::vector<SweepVariant> variants =
      sweepVariants(parse("mode: random\ncount: 3\nseed: 42\naxes:\n  - {param: a, range: {from: 0, to: 1}}\n"
                          "  - {param: c, values: [10, 20, 30]}\n"));
  EXPECT_EQ(rows(variants), (std::vector<std::string>{"0.7551555|20", "0.7521452|10", "0.903269|10"}));
  // u is the top 53 bits of the generator's output: the first with seed 42, by hand.
  std::mt19937_64 engine(42);
  EXPECT_EQ(variants[0].values[0][0],
            static_cast<double>(static_cast<float>(static_cast<double>(engine() >> 11) * 0x1p-53)));
}

TEST(SweepVariants, TheStandardGenerator) {
  std::mt19937_64 engine;  // the standard's own check value ([rand.predef])
  engine.discard(9999);
  EXPECT_EQ(engine(), 9981545732273789042ull);
}

}  // namespace
}  // namespace fracaleido::timeline
