// The sweep job on lavapipe, validation layer on: one renderer (shaders compiled once) serves
// every variant of a sweep, since variants share the operator stack and resolution.
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "../output/scratch_dir.h"
#include "job/sweep_job.h"

namespace fracaleido::job {
namespace {

namespace fs = std::filesystem;
using output::testing::ScratchDir;

const std::string kTimeline = R"(version: 1
output: {resolution: [32, 18], frames: 1}
render: {max_steps: 60}
fractal:
  iterations: 8
  operators:
    - plane_fold: {normal: [0.71, 0.71, 0]}
    - sphere_fold: {min_radius2: 0.25, fixed_radius2: 1.0}
camera: {position: [-1.32, -2.15, 1.15], up: [0, 0, 1], fov: 56}
)";

TEST(SweepJob, OneRendererForEveryVariant) {
  const ScratchDir dir;
  std::ofstream(dir / "t.yaml") << kTimeline;
  std::ofstream(dir / "s.yaml") << "timeline: t.yaml\naxes:\n  - {param: fractal.scale, values: [1.8, 2.2]}\n"
                                   "  - {param: light.direction, values: [[-1, 1, -1], [1, 1, -1]]}\n";
  SweepRequest request;
  request.sweepFile = dir / "s.yaml";
  request.outputFolder = dir / "out";
  request.device.validation = true;
  std::vector<int> done;
  SweepCallbacks callbacks;
  callbacks.variantDone = [&](const VariantProgress& p) { done.push_back(p.index); };
  const SweepResult result = runSweep(request, callbacks);
  EXPECT_EQ(result.written, 4);
  EXPECT_EQ(done, (std::vector<int>{0, 1, 2, 3}));
  EXPECT_EQ(result.renderers, 1) << "shaders compiled once for the whole sweep";
  EXPECT_EQ(result.validationErrors, 0);
  EXPECT_EQ(result.plan.resolution, glm::ivec2(32, 18));
  ASSERT_TRUE(result.contactSheet);
  EXPECT_EQ(*result.contactSheet, dir / "out" / "contact_sheet.png");
  EXPECT_EQ(result.missing, 0);
}

}  // namespace
}  // namespace fracaleido::job
