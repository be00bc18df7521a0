#pragma once
// The one check between choosing a device and allocating a frame on it: a resolution the
// device cannot hold is bad input (exit 2), named where it was given.
#include "gpu/context.h"
#include "render/frame_renderer.h"
#include "timeline/timeline.h"

namespace fracaleido::job {

// Throws UsageError on --resolution when `fromFlag`, else InputError at output.resolution,
// when a renderer with `options` for the timeline's resolution does not fit `context`'s device
// (render/memory_budget.h says why).
void checkFrameFitsDevice(const gpu::Context& context, const timeline::Timeline& timeline, bool fromFlag,
                          const render::RendererOptions& options);

}  // namespace fracaleido::job
