#pragma once
// The shade pass's output images (shaders/shade.comp, after the last sample) -> FrameBuffers
// planes (internal to engine/render). They reach host memory a band of rows at a time through
// one staging buffer (FrameRenderer), and each band is appended to the planes here before the
// next is copied, so no full-frame copy of an output ever exists on the host.
#include <array>
#include <span>

#include "core/aovs.h"
#include "core/frame_buffers.h"

namespace fracaleido::render {

// One band of rows of each output image, as Commands::copyImageRowsToBuffer leaves them: the
// same number of tightly packed rgba32f texels in each span (whole rows of the frame). Without
// AOVs only `color` is there and the AOV images' spans are empty.
struct OutputTexels {
  std::span<const float> color;  // rgb premultiplied, a coverage
  // The AOV images in kAovs' numbering (Aov::image): each row's components where it says.
  std::array<std::span<const float>, kAovImages> aovImages;
};

// Reserves the planes the bands will fill (rgba; with `aovs` also one plane per row of kAovs)
// for out.width x out.height, empty, so appending never reallocates.
void reserveOutputPlanes(FrameBuffers& out, bool aovs);

// Appends the band's pixels to the planes of `out`: bands must come top row first, each
// starting where the last ended. The AOV planes grow only when the band has AOV texels.
// InternalError when the spans disagree in size or the band runs past the frame.
void appendOutputRows(const OutputTexels& band, FrameBuffers& out);

}  // namespace fracaleido::render
