#include "job/render_session.h"

#include "job/frame_fit.h"

namespace fracaleido::job {

RenderSession::RenderSession(const DeviceChoice& device, const render::RendererOptions& options)
    : context_(gpu::ContextOptions{device.device, device.validation}), options_(options) {}

render::FrameRenderer& RenderSession::rendererFor(const timeline::Timeline& timeline, bool resolutionFromFlag,
                                                  const scene::FrameState& like) {
  const fractal::OperatorStack stack = timeline::operatorStack(timeline);
  const glm::ivec2 resolution = timeline.output.resolution.value;
  if (renderer_ && renderer_->stack() == stack && renderer_->resolution() == resolution) return *renderer_;
  renderer_.reset();  // the old images go before the new ones are allocated
  checkFrameFitsDevice(context_, timeline, resolutionFromFlag, options_);
  renderer_.emplace(context_, compiler_, stack, resolution, options_);
  ++made_;
  renderer_->warmUp(like);
  return *renderer_;
}

}  // namespace fracaleido::job
