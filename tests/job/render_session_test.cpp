#include "job/render_session.h"

#include <gtest/gtest.h>

#include "core/errors.h"

namespace fracaleido::job {
namespace {

timeline::Timeline timelineOf(const std::string& operators, const std::string& resolution) {
  return timeline::parseTimeline("version: 1\noutput: {resolution: " + resolution + "}\nfractal:\n  operators:\n" +
                                     operators + "camera: {position: [0, 0, 3.2]}\n",
                                 "t.yaml");
}

const std::string kFolds = "    - plane_fold: {normal: [1, 1, 0]}\n    - sphere_fold: {}\n";

}  // namespace

// One renderer while the operator stack and the resolution stay; a new one (warmed up, its
// frame checked against the device first) when either changes.
TEST(RenderSession, KeepsItsRendererWhileTheStackAndResolutionStay) {
  RenderSession session({}, {.aovs = false});
  const timeline::Timeline a = timelineOf(kFolds, "[32, 18]");
  render::FrameRenderer* first = &session.rendererFor(a, false, timeline::evaluate(a, 0));
  EXPECT_EQ(&session.rendererFor(a, false, timeline::evaluate(a, 0)), first);
  // Other values of the same stack: the same renderer.
  const timeline::Timeline b =
      timelineOf("    - plane_fold: {normal: [0, 1, 1]}\n    - sphere_fold: {min_radius2: 0.3}\n", "[32, 18]");
  EXPECT_EQ(&session.rendererFor(b, false, timeline::evaluate(b, 0)), first);
  EXPECT_EQ(session.renderersMade(), 1);
  const timeline::Timeline wider = timelineOf(kFolds, "[40, 18]");
  EXPECT_EQ(session.rendererFor(wider, false, timeline::evaluate(wider, 0)).resolution(), glm::ivec2(40, 18));
  const timeline::Timeline other = timelineOf("    - box_fold: {}\n", "[40, 18]");
  render::FrameRenderer& boxed = session.rendererFor(other, false, timeline::evaluate(other, 0));
  EXPECT_EQ(boxed.stack(), fractal::OperatorStack{&fractal::operatorNamed("box_fold")});
  EXPECT_EQ(session.renderersMade(), 3);
  EXPECT_EQ(boxed.render(timeline::evaluate(other, 0)).width, 40);
  EXPECT_EQ(session.validationErrors(), 0);
}

// A frame the device cannot hold is bad input, blamed on --resolution when the flag gave it.
TEST(RenderSession, AFrameTooLargeForTheDeviceIsTheFlagsFault) {
  RenderSession session({}, {.aovs = true});
  const timeline::Timeline huge = timelineOf(kFolds, "[16384, 16384]");
  // The largest frame a timeline may ask for: 38 GiB with AOVs, more than lavapipe or most GPUs
  // hold (one with that much memory renders it, and has nothing to blame).
  try {
    session.rendererFor(huge, true, timeline::evaluate(huge, 0));
    GTEST_SKIP() << "this device holds a 16384x16384 frame with AOVs";
  } catch (const UsageError&) {
  }
  EXPECT_THROW(session.rendererFor(huge, false, timeline::evaluate(huge, 0)), InputError);
  EXPECT_EQ(session.renderersMade(), 0);
}

}  // namespace fracaleido::job
