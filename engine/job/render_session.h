#pragma once
// The device side of every job that renders (still, render, sweep), set up one way: the Vulkan
// context, the shader compiler, and a frame renderer for a timeline's operator stack and
// resolution, checked against the device before anything is allocated (frame_fit.h) and
// warmed up on a frame like the ones to come.
#include <optional>

#include "gpu/context.h"
#include "job/still_job.h"
#include "render/frame_renderer.h"
#include "shader/compiler.h"
#include "timeline/timeline.h"

namespace fracaleido::job {

// `options` with the images that `timeline`'s frames need and no others
// (render::RendererOptions::shadows, shadowsBeyondFourLights, glow: none of them animatable).
render::RendererOptions imageNeeds(const timeline::Timeline& timeline, render::RendererOptions options);

class RenderSession {
 public:
  // `options` are the same for every renderer of the session (AOVs or not, frames planned).
  RenderSession(const DeviceChoice& device, const render::RendererOptions& options);

  // A renderer for `timeline`'s operator stack and output resolution: the session's current
  // one when both match (shaders compile per stack, images are sized per resolution) and it
  // has the images the timeline's shadows and glow need (imageNeeds), else a
  // new one, warmed up for `like` (its colouring and AO mode), whose images replace the old
  // one's (released first). `resolutionFromFlag`: a frame too large for the device is then
  // --resolution's fault, else the timeline's.
  render::FrameRenderer& rendererFor(const timeline::Timeline& timeline, bool resolutionFromFlag,
                                     const scene::FrameState& like);

  int renderersMade() const { return made_; }
  // The validation layer's messages so far (gpu::Context::validationCounts).
  int validationErrors() const { return context_.validationCounts().errors; }

 private:
  gpu::Context context_;
  shader::ShaderCompiler compiler_;
  render::RendererOptions options_;
  render::RendererOptions rendererOptions_;  // renderer_'s
  std::optional<render::FrameRenderer> renderer_;
  int made_ = 0;
};

}  // namespace fracaleido::job
