// The DE-alone ceiling (tools/bench/harness/de_ceiling.h): its kernel evaluates the scene's own
// distance estimator, step after step, as the CPU reference does, and its figures add up.
#include <gtest/gtest.h>

#include <cmath>

#include "core/errors.h"
#include "de_ceiling.h"
#include "flop_table.h"
#include "gpu_test_support.h"

namespace fracaleido::bench {
namespace {

using testing::GpuTest;

TEST_F(GpuTest, DeCeilingKernelMarchesTheScenesDistanceEstimator) {
  const fractal::FractalParams params = testing::devilsHedronParams();
  constexpr int kSteps = 4;
  constexpr uint32_t kInvocations = 100;  // not a whole workgroup: the sink holds exactly these
  for (int rays : {2, 4, 8}) {
    const std::vector<float> gpu = runDeThroughput(context(), compiler(), params, rays, kSteps, kInvocations);
    ASSERT_EQ(gpu.size(), size_t{kInvocations} * static_cast<size_t>(rays));
    int nearSurface = 0;
    for (uint32_t i = 0; i < kInvocations; ++i) {
      const std::vector<float> cpu = deThroughputCpu(params, rays, kSteps, i);
      for (size_t k = 0; k < cpu.size(); ++k) {
        const float g = gpu[i * static_cast<size_t>(rays) + k];
        EXPECT_NEAR(g, cpu[k], 1e-4f * std::max(1.0f, std::abs(cpu[k]))) << "invocation " << i << " ray " << k;
        nearSurface += cpu[k] < 0.5f * deThroughputStartRadius(params) ? 1 : 0;
      }
    }
    // The rays close in on the fractal: their last DEs are well below the start radius.
    EXPECT_GT(nearSurface, static_cast<int>(kInvocations) * rays / 2) << rays << " rays";
  }
}

TEST_F(GpuTest, DeCeilingCountsItsEvaluationsAndFlops) {
  const fractal::FractalParams params = testing::devilsHedronParams();
  const DeCeiling c = measureDeCeiling(context(), compiler(), params, 4, 0.02, 1);
  EXPECT_EQ(c.rays, 4);
  EXPECT_EQ(c.flopsPerDe, flopsPerDistanceEstimate(params));
  // 65536 invocations of 4 rays, a whole number of steps each.
  const double steps = c.evaluations / (65536.0 * 4);
  EXPECT_GE(steps, 1.0);
  EXPECT_EQ(steps, std::floor(steps));
  EXPECT_GT(c.seconds, 0.0);
  EXPECT_NEAR(c.flopRate(), c.evaluations / c.seconds * c.flopsPerDe, 1e-9 * c.flopRate());
  EXPECT_THROW(runDeThroughput(context(), compiler(), params, 3, 1, 1), InternalError);
}

}  // namespace
}  // namespace fracaleido::bench
