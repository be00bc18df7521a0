#include "job/frame_fit.h"

#include "core/errors.h"
#include "render/memory_budget.h"

namespace fracaleido::job {

void checkFrameFitsDevice(const gpu::Context& context, const timeline::Timeline& timeline, bool fromFlag,
                          const render::RendererOptions& options) {
  const timeline::Param<glm::ivec2>& resolution = timeline.output.resolution;
  // The march's rays and the tile size decide what it allocates.
  const render::RendererOptions resolved = render::resolvedOptions(context, resolution.value, options);
  const std::optional<std::string> why = render::whyFrameDoesNotFit(
      render::frameMemory(resolution.value, resolved, context.limits().maxStorageBufferBytes), context.limits(),
      context.device().name);
  if (!why) return;
  const std::string advice = ": lower the resolution";
  if (fromFlag) throw UsageError("--resolution", *why + advice);
  throw InputError(resolution.loc, "output.resolution", *why + advice);
}

}  // namespace fracaleido::job
