// The render job on lavapipe, with the validation layer on: a sequence frame is the still of
// that frame, a PNG still (rendered without AOVs) has the pixels of one rendered with them and
// an EXR has every channel, --frames picks frames, existing frames are refused, resumed or
// overwritten, and bad input writes nothing.
#include <filesystem>
#include <fstream>

#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include "../output/scratch_dir.h"
#include "core/errors.h"
#include "gpu/context.h"
#include "job/render_job.h"
#include "output/atomic_file.h"
#include "output/image_writer.h"
#include "render/frame_renderer.h"
#include "shader/compiler.h"
#include "timeline/timeline.h"

namespace fracaleido::job {
namespace {

namespace fs = std::filesystem;
using output::testing::ScratchDir;

// 4 frames at 2 fps of a small Devils Hedron, the camera swinging round it.
const std::string kTimeline = R"(version: 1
output: {resolution: [48, 27], fps: 2, frames: 4}
render: {max_steps: 60}
fractal:
  iterations: 8
  operators:
    - plane_fold: {normal: [0.71, 0.71, 0]}
    - plane_fold: {normal: [0.71, 0, 0.71]}
    - plane_fold: {normal: [0, 0.71, 0.71]}
    - sphere_fold: {min_radius2: 0.25, fixed_radius2: 1.0}
camera:
  position:
    keys:
      - {time: 0, value: [-1.32, -2.15, 1.15]}
      - {time: 1.5, value: [2.15, -1.32, 1.15]}
  up: [0, 0, 1]
  fov: 56
)";

struct Scene {
  ScratchDir dir;
  fs::path timeline = dir / "t.yaml";
  Scene() { std::ofstream(timeline) << kTimeline; }

  RenderRequest request(const std::string& pattern = "f_####.exr") const {
    RenderRequest r;
    r.timeline = timeline;
    r.output = (dir / pattern).string();
    r.device.validation = true;
    return r;
  }
};

std::vector<float> pixels(const fs::path& path) {
  auto input = OIIO::ImageInput::open(path.string());
  if (!input) throw std::runtime_error("cannot open " + path.string());
  const OIIO::ImageSpec& spec = input->spec();
  std::vector<float> data(spec.image_pixels() * static_cast<size_t>(spec.nchannels));
  input->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, data.data());
  return data;
}

fs::file_time_type modified(const fs::path& path) { return fs::last_write_time(path); }

TEST(RenderJob, EveryFrameIsTheStillOfThatFrame) {
  Scene scene;
  std::vector<int> progressFrames;
  RenderCallbacks callbacks;
  callbacks.frameDone = [&](const FrameProgress& p) {
    progressFrames.push_back(p.frame);
    EXPECT_EQ(p.total, 4);
    EXPECT_EQ(p.done, static_cast<int>(progressFrames.size()));
  };
  const RenderResult result = renderSequence(scene.request(), callbacks);
  EXPECT_EQ(result.written, 4);
  EXPECT_EQ(result.validationErrors, 0);
  EXPECT_EQ(progressFrames, (std::vector<int>{0, 1, 2, 3}));
  EXPECT_EQ(scene.dir.names(),
            (std::vector<std::string>{"f_0000.exr", "f_0001.exr", "f_0002.exr", "f_0003.exr", "t.yaml"}));

  StillRequest still;
  still.timeline = scene.timeline;
  still.frame = 2;
  still.output = scene.dir / "still.exr";
  renderStill(still);
  EXPECT_EQ(pixels(scene.dir / "f_0002.exr"), pixels(still.output)) << "frame 2 of the sequence is frame 2";
  EXPECT_NE(pixels(scene.dir / "f_0001.exr"), pixels(still.output)) << "the camera moves";
}

// Frame 1 of the scene as a still to `name` in its folder, on a device with validation.
StillRequest stillOfFrameOne(const Scene& scene, const std::string& name) {
  StillRequest still;
  still.timeline = scene.timeline;
  still.frame = 1;
  still.output = scene.dir / name;
  still.device.validation = true;
  return still;
}

// A display image is rendered without AOVs (render::RendererOptions::aovs); with every plane, as
// an EXR is, the same frame gives the same pixels.
TEST(RenderJob, APngStillIsTheSameWithoutAovs) {
  Scene scene;
  const StillRequest still = stillOfFrameOne(scene, "still.png");
  renderStill(still);

  // Frame 1 as renderStill makes it, but from a renderer with AOVs.
  const timeline::Timeline timeline = timeline::loadTimelineFile(scene.timeline, {});
  const double seconds = timeline::frameTime(timeline, 1);
  const scene::FrameState state = timeline::evaluate(timeline, seconds);
  gpu::Context context(gpu::ContextOptions{.device = "", .validation = true});
  const shader::ShaderCompiler compiler(std::nullopt);
  const render::RendererOptions everyPlane{.aovs = true};
  render::FrameRenderer renderer(context, compiler, timeline::operatorStack(timeline), state.resolution, everyPlane);
  FrameBuffers frame = renderer.render(state);
  ASSERT_EQ(frame.aovs[aov::kTrap].size(), 3 * frame.pixelCount());
  const ColorSetup colors({}, &timeline, OutputKind::Image);
  colors.toWorkingSpace(frame);
  const fs::path withAovs = scene.dir / "with_aovs.png";
  output::writeImage(withAovs, frame, imageWriteSettings(colors, state.background, state.exposure, 0, {}));
  EXPECT_EQ(pixels(still.output), pixels(withAovs));
  EXPECT_EQ(context.validationCounts().errors, 0);
}

TEST(RenderJob, AnExrStillHasEveryChannel) {
  Scene scene;
  const StillRequest still = stillOfFrameOne(scene, "still.exr");
  renderStill(still);
  auto input = OIIO::ImageInput::open(still.output.string());
  ASSERT_TRUE(input);
  EXPECT_EQ(input->spec().channelnames,
            (std::vector<std::string>{"R",        "G",        "B",        "A",      "Z",      "AO",    "shadow",
                                      "steps",    "N.X",      "N.Y",      "N.Z",    "P.X",    "P.Y",   "P.Z",
                                      "albedo.R", "albedo.G", "albedo.B", "trap.X", "trap.Y", "trap.Z"}));
}

TEST(RenderJob, FramesPicksSomeFrames) {
  Scene scene;
  RenderRequest request = scene.request("f_%02d.png");
  request.frames = "3,0";
  const RenderResult result = renderSequence(request);
  EXPECT_EQ(result.plan.frames, (std::vector<int>{0, 3}));
  EXPECT_EQ(scene.dir.names(), (std::vector<std::string>{"f_00.png", "f_03.png", "t.yaml"}));
}

TEST(RenderJob, ExistingFramesAreRefusedResumedOrOverwritten) {
  Scene scene;
  RenderRequest request = scene.request();
  request.frames = "0-2";
  renderSequence(request);
  const fs::path f0 = scene.dir / "f_0000.exr", f1 = scene.dir / "f_0001.exr";
  const auto f0Time = modified(f0);

  // Refused before anything is written.
  request.frames.reset();
  try {
    renderSequence(request);
    FAIL() << "frames already there must be refused";
  } catch (const UsageError& e) {
    EXPECT_EQ(std::string(e.what()), "fracaleido: error: -o: '" + scene.dir.path().string() +
                                         "' already holds 3 frames of '" + request.output +
                                         "' (0-2): give --resume to render only the missing frames, or --overwrite to "
                                         "replace them");
  }
  EXPECT_EQ(scene.dir.names().size(), 4u);

  // Resume: frame 1 lost, a temporary left by a killed run, frame 3 never rendered.
  fs::remove(f1);
  std::ofstream(output::temporarySibling(f1, "dead01")) << "half";
  request.existing = ExistingFrames::Resume;
  const RenderResult resumed = renderSequence(request);
  EXPECT_EQ(resumed.plan.frames, (std::vector<int>{1, 3}));
  EXPECT_EQ(resumed.plan.skipped, 2);
  EXPECT_EQ(resumed.plan.removedTemporaries, 1);
  EXPECT_EQ(modified(f0), f0Time) << "frames already there are left alone";
  EXPECT_EQ(scene.dir.names(),
            (std::vector<std::string>{"f_0000.exr", "f_0001.exr", "f_0002.exr", "f_0003.exr", "t.yaml"}));

  // Nothing left to do: the device is not even started.
  const RenderResult nothing = renderSequence(request);
  EXPECT_TRUE(nothing.plan.frames.empty());
  EXPECT_EQ(nothing.written, 0);

  request.existing = ExistingFrames::Overwrite;
  request.frames = "0";
  EXPECT_EQ(renderSequence(request).written, 1);
  EXPECT_NE(modified(f0), f0Time);
}

TEST(RenderJob, BadInputWritesNothing) {
  Scene scene;
  RenderRequest request = scene.request("f.exr");
  EXPECT_THROW(renderSequence(request), UsageError);
  request = scene.request("f_####.bmp");
  EXPECT_THROW(renderSequence(request), UsageError);
  request = scene.request();
  request.frames = "9";
  EXPECT_THROW(renderSequence(request), UsageError);
  std::ofstream(scene.timeline) << kTimeline << "light: {intensity: -1}\n";
  EXPECT_THROW(renderSequence(scene.request()), InputError);
  EXPECT_EQ(scene.dir.names(), (std::vector<std::string>{"t.yaml"}));
}

}  // namespace
}  // namespace fracaleido::job
