#include "job/render_session.h"

#include "job/frame_fit.h"

namespace fracaleido::job {
namespace {

// Whether a renderer made with `have` holds every image that one made with `need` would.
bool holdsImages(const render::RendererOptions& have, const render::RendererOptions& need) {
  return (have.shadows || !need.shadows) && (have.shadowsBeyondFourLights || !need.shadowsBeyondFourLights) &&
         (have.glow || !need.glow);
}

}  // namespace

render::RendererOptions imageNeeds(const timeline::Timeline& timeline, render::RendererOptions options) {
  options.shadows = options.shadowsBeyondFourLights = false;
  for (size_t i = 0; i < timeline.lights.size(); ++i) {
    if (!timeline.lights[i].shadows.value) continue;
    options.shadows = true;
    if (i >= 4) options.shadowsBeyondFourLights = true;
  }
  options.glow = timeline.glow.enabled.value;
  return options;
}

RenderSession::RenderSession(const DeviceChoice& device, const render::RendererOptions& options)
    : context_(gpu::ContextOptions{device.device, device.validation}), options_(options) {}

render::FrameRenderer& RenderSession::rendererFor(const timeline::Timeline& timeline, bool resolutionFromFlag,
                                                  const scene::FrameState& like) {
  const fractal::OperatorStack stack = timeline::operatorStack(timeline);
  const glm::ivec2 resolution = timeline.output.resolution.value;
  const render::RendererOptions options = imageNeeds(timeline, options_);
  if (renderer_ && renderer_->stack() == stack && renderer_->resolution() == resolution &&
      holdsImages(rendererOptions_, options))
    return *renderer_;
  renderer_.reset();  // the old images go before the new ones are allocated
  checkFrameFitsDevice(context_, timeline, resolutionFromFlag, options);
  renderer_.emplace(context_, compiler_, stack, resolution, options);
  rendererOptions_ = options;
  ++made_;
  renderer_->warmUp(like);
  return *renderer_;
}

}  // namespace fracaleido::job
