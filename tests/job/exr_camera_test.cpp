// Every EXR frame carries its camera (docs/export.md): OpenEXR's worldToNDC takes the P AOV of
// each hit pixel back to that pixel's centre, worldToCamera's z is the Z AOV, and
// fracaleido:camera.* are the timeline's values at that frame.
#include <cmath>
#include <filesystem>
#include <fstream>

#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>
#include <glm/gtc/type_ptr.hpp>
#include <glm/mat4x4.hpp>

#include "../output/scratch_dir.h"
#include "job/render_job.h"
#include "timeline/timeline.h"

namespace fracaleido::job {
namespace {

namespace fs = std::filesystem;

// A Menger sponge seen by a camera that moves, rolls and zooms; one sample per pixel, so P is
// the hit of the ray through the pixel's centre.
const std::string kTimeline = R"(version: 1
output: {resolution: [64, 36], fps: 4, frames: 3}
render: {max_steps: 120, samples: 1}
fractal:
  iterations: 4
  scale: 3
  offset: [-2, -2, -2]
  operators:
    - plane_fold: {normal: [1, 0, 0]}
    - plane_fold: {normal: [0, 1, 0]}
    - plane_fold: {normal: [0, 0, 1]}
    - plane_fold: {normal: [1, -1, 0]}
    - plane_fold: {normal: [1, 0, -1]}
    - plane_fold: {normal: [0, 1, -1]}
    - plane_fold: {normal: [0, 0, 1], distance: 0.3333333}
camera:
  position:
    keys:
      - {time: 0, value: [2.1, 1.3, 2.6]}
      - {time: 0.5, value: [-1.8, 1.9, 2.4]}
  look_at: [0.1, -0.05, 0.0]
  fov: {keys: [{time: 0, value: 50}, {time: 0.5, value: 38}]}
  roll: {keys: [{time: 0, value: 0}, {time: 0.5, value: 25}]}
)";

struct ExrFrame {
  OIIO::ImageSpec spec;
  std::vector<float> pixels;
  float channel(int x, int y, const std::string& name) const {
    const int c = spec.channelindex(name);
    return pixels[(static_cast<size_t>(y) * static_cast<size_t>(spec.width) + static_cast<size_t>(x)) *
                      static_cast<size_t>(spec.nchannels) +
                  static_cast<size_t>(c)];
  }
  glm::mat4 matrix(const std::string& name) const {
    const OIIO::ParamValue* value = spec.find_attribute(name, OIIO::TypeDesc::TypeMatrix44);
    if (!value) throw std::runtime_error("no m44f attribute " + name);
    return glm::make_mat4(static_cast<const float*>(value->data()));
  }
  glm::vec3 vector(const std::string& name) const {
    const OIIO::ParamValue* value = spec.find_attribute(name, OIIO::TypeDesc::TypeVector);
    if (!value) throw std::runtime_error("no v3f attribute " + name);
    return glm::make_vec3(static_cast<const float*>(value->data()));
  }
};

ExrFrame readExr(const fs::path& path) {
  auto input = OIIO::ImageInput::open(path.string());
  if (!input) throw std::runtime_error("cannot open " + path.string());
  ExrFrame frame{input->spec(), {}};
  frame.pixels.resize(frame.spec.image_pixels() * static_cast<size_t>(frame.spec.nchannels));
  input->read_image(0, 0, 0, frame.spec.nchannels, OIIO::TypeDesc::FLOAT, frame.pixels.data());
  return frame;
}

}  // namespace

TEST(ExrCamera, WorldToNdcTakesEveryHitBackToItsPixel) {
  output::testing::ScratchDir dir;
  std::ofstream(dir / "t.yaml") << kTimeline;
  RenderRequest request;
  request.timeline = dir / "t.yaml";
  request.output = (dir / "f_####.exr").string();
  request.device.validation = true;
  ASSERT_EQ(renderSequence(request).written, 3);
  const timeline::Timeline timeline = timeline::loadTimelineFile(request.timeline, {});

  for (int f = 0; f < 3; ++f) {
    SCOPED_TRACE("frame " + std::to_string(f));
    const ExrFrame exr = readExr(dir / ("f_000" + std::to_string(f) + ".exr"));
    const glm::mat4 toNdc = exr.matrix("worldToNDC");
    const glm::mat4 toCamera = exr.matrix("worldToCamera");
    int hits = 0;
    double worstPixel = 0, worstDepth = 0;
    for (int y = 0; y < exr.spec.height; ++y) {
      for (int x = 0; x < exr.spec.width; ++x) {
        const float depth = exr.channel(x, y, "Z");
        if (!std::isfinite(depth)) continue;
        ++hits;
        const glm::vec4 p(exr.channel(x, y, "P.X"), exr.channel(x, y, "P.Y"), exr.channel(x, y, "P.Z"), 1);
        const glm::vec4 h = toNdc * p;
        worstPixel =
            std::max({worstPixel, std::abs(h.x / h.w * 64.0 - (x + 0.5)), std::abs(h.y / h.w * 36.0 - (y + 0.5))});
        worstDepth = std::max(worstDepth, std::abs(static_cast<double>((toCamera * p).z - depth)) / depth);
      }
    }
    EXPECT_GT(hits, 300) << "the sponge fills part of the frame";
    EXPECT_LT(worstPixel, 0.01) << "pixels from the P AOV through worldToNDC";
    EXPECT_LT(worstDepth, 1e-4) << "relative difference of worldToCamera's z and the Z AOV";

    const scene::FrameState state = timeline::evaluate(timeline, timeline::frameTime(timeline, f));
    const glm::vec3 position = exr.vector("fracaleido:camera.position");
    for (int i = 0; i < 3; ++i) EXPECT_FLOAT_EQ(position[i], state.camera.position[i]);
    EXPECT_FLOAT_EQ(exr.spec.get_float_attribute("fracaleido:camera.fov"), state.camera.fovDegrees);
    EXPECT_FLOAT_EQ(exr.spec.get_float_attribute("fracaleido:camera.roll"), state.camera.rollDegrees);
    EXPECT_FLOAT_EQ(exr.spec.get_float_attribute("fracaleido:camera.focus_distance"), state.camera.focusDistance);
  }
}

}  // namespace fracaleido::job
