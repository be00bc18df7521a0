// The sweep's manifest text, --shard parsing and variant names: no device needed.
#include <gtest/gtest.h>

#include "core/errors.h"
#include "job/sweep_job.h"
#include "job/sweep_manifest.h"

namespace fracaleido::job {
namespace {

timeline::SweepFile sweepOf(const std::string& text) {
  return timeline::parseSweepFile("timeline: t.yaml\n" + text, "s,1.yaml", "dir");
}

TEST(SweepManifest, CsvAndJson) {
  const timeline::SweepFile sweep = sweepOf(
      "mode: zip\naxes:\n  - {param: fractal.scale, values: [1.8, 2.25]}\n"
      "  - {param: light.direction, values: [[1, 0, 0], [0, -0.5, 1e-5]]}\n");
  const std::vector<timeline::SweepVariant> variants = timeline::sweepVariants(sweep);
  const SweepManifest manifest{&sweep, &variants, {"variant_0000.png", "variant_0001.png"}};
  EXPECT_EQ(manifestCsv(manifest),
            "index,file,fractal.scale,light.direction\n"
            "0,variant_0000.png,1.8,1 0 0\n"
            "1,variant_0001.png,2.25,0 -0.5 1e-05\n");
  EXPECT_EQ(manifestJson(manifest),
            "{\n"
            "  \"sweep\": \"s,1.yaml\",\n"
            "  \"timeline\": \"dir/t.yaml\",\n"
            "  \"mode\": \"zip\",\n"
            "  \"params\": [\"fractal.scale\", \"light.direction\"],\n"
            "  \"variants\": [\n"
            "    {\"index\": 0, \"file\": \"variant_0000.png\", \"values\": {\"fractal.scale\": 1.8, "
            "\"light.direction\": [1, 0, 0]}},\n"
            "    {\"index\": 1, \"file\": \"variant_0001.png\", \"values\": {\"fractal.scale\": 2.25, "
            "\"light.direction\": [0, -0.5, 1e-05]}}\n"
            "  ]\n"
            "}\n");
}

TEST(SweepManifest, RandomRecordsCountAndSeedAndCsvQuotes) {
  const timeline::SweepFile sweep =
      sweepOf("mode: random\ncount: 1\nseed: 9\naxes:\n  - {param: \"a,\\\"b\", values: [3]}\n");
  const std::vector<timeline::SweepVariant> variants = timeline::sweepVariants(sweep);
  const SweepManifest manifest{&sweep, &variants, {"variant_0000.png"}};
  EXPECT_EQ(manifestCsv(manifest), "index,file,\"a,\"\"b\"\n0,variant_0000.png,3\n");
  const std::string json = manifestJson(manifest);
  EXPECT_NE(json.find("  \"mode\": \"random\",\n  \"count\": 1,\n  \"seed\": 9,\n"), std::string::npos) << json;
  EXPECT_NE(json.find("\"params\": [\"a,\\\"b\"]"), std::string::npos) << json;
}

TEST(SweepJob, VariantNamesGrowWithTheCount) {
  EXPECT_EQ(variantName(3, 9), "variant_0003");
  EXPECT_EQ(variantName(9999, 10000), "variant_9999");
  EXPECT_EQ(variantName(7, 10001), "variant_00007");
}

TEST(SweepJob, ShardFlag) {
  EXPECT_EQ(parseShard("0/4").index, 0);
  EXPECT_EQ(parseShard("3/4").count, 4);
  const auto message = [](const std::string& text) {
    try {
      parseShard(text);
    } catch (const UsageError& e) {
      return std::string(e.what());
    }
    return std::string("(no error)");
  };
  EXPECT_EQ(message("4/4"), "fracaleido: error: --shard: I must be between 0 and N-1 in I/N, got '4/4'");
  EXPECT_EQ(message("0/0"), "fracaleido: error: --shard: I must be between 0 and N-1 in I/N, got '0/0'");
  EXPECT_EQ(message("1"), "fracaleido: error: --shard: expected I/N such as 0/4 (shard I of N, 0-based), got '1'");
  EXPECT_EQ(message("-1/2"), "fracaleido: error: --shard: I must be between 0 and N-1 in I/N, got '-1/2'");
}

}  // namespace
}  // namespace fracaleido::job
