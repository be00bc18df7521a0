#include "render/readback.h"

#include "core/errors.h"

namespace fracaleido::render {

void unpackOutputs(const OutputTexels& texels, FrameBuffers& out) {
  const size_t pixels = out.pixelCount();
  for (std::span<const float> image : {texels.color, texels.albedo, texels.surface, texels.normal, texels.trap})
    if (image.size() < 4 * pixels) throw InternalError("unpackOutputs: an output image is smaller than the frame");

  out.rgba.assign(texels.color.begin(), texels.color.begin() + static_cast<std::ptrdiff_t>(4 * pixels));
  out.depth.resize(pixels);
  out.steps.resize(pixels);
  out.ao.resize(pixels);
  out.normal.resize(3 * pixels);
  out.albedo.resize(3 * pixels);
  out.trap.resize(3 * pixels);
  for (size_t i = 0; i < pixels; ++i) {
    out.depth[i] = texels.surface[4 * i];
    out.steps[i] = texels.surface[4 * i + 1];
    out.ao[i] = texels.albedo[4 * i + 3];
    for (size_t c = 0; c < 3; ++c) {
      out.normal[3 * i + c] = texels.normal[4 * i + c];
      out.albedo[3 * i + c] = texels.albedo[4 * i + c];
      out.trap[3 * i + c] = texels.trap[4 * i + c];
    }
  }
}

}  // namespace fracaleido::render
