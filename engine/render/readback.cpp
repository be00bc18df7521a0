#include "render/readback.h"

#include "core/errors.h"

namespace fracaleido::render {
namespace {

bool hasAovs(const OutputTexels& band) { return !band.surface.empty(); }

void checkBand(const OutputTexels& band, const FrameBuffers& out) {
  const size_t texels = band.color.size();
  if (texels % 4 != 0 || out.rgba.size() + texels > 4 * out.pixelCount())
    throw InternalError("appendOutputRows: the band runs past the frame");
  if (!hasAovs(band)) return;
  for (std::span<const float> image : {band.albedo, band.surface, band.normal, band.trap})
    if (image.size() != texels) throw InternalError("appendOutputRows: the output images' bands differ in size");
  if (out.depth.size() != out.rgba.size() / 4)
    throw InternalError("appendOutputRows: a band with AOVs after bands without them");
}

// The AOV planes grow by `pixels`; returns where the new pixels start.
size_t growAovPlanes(FrameBuffers& out, size_t pixels) {
  const size_t start = out.depth.size(), end = start + pixels;
  out.depth.resize(end);
  out.steps.resize(end);
  out.ao.resize(end);
  out.normal.resize(3 * end);
  out.albedo.resize(3 * end);
  out.trap.resize(3 * end);
  return start;
}

}  // namespace

void reserveOutputPlanes(FrameBuffers& out, bool aovs) {
  const size_t pixels = out.pixelCount();
  out.rgba.clear();
  out.rgba.reserve(4 * pixels);
  if (!aovs) return;
  for (std::vector<float>* plane : {&out.depth, &out.steps, &out.ao}) plane->reserve(pixels);
  for (std::vector<float>* plane : {&out.normal, &out.albedo, &out.trap}) plane->reserve(3 * pixels);
}

void appendOutputRows(const OutputTexels& band, FrameBuffers& out) {
  checkBand(band, out);
  out.rgba.insert(out.rgba.end(), band.color.begin(), band.color.end());
  if (!hasAovs(band)) return;
  const size_t pixels = band.color.size() / 4, start = growAovPlanes(out, pixels);
  for (size_t i = 0; i < pixels; ++i) {
    const size_t o = start + i;
    out.depth[o] = band.surface[4 * i];
    out.steps[o] = band.surface[4 * i + 1];
    out.ao[o] = band.albedo[4 * i + 3];
    for (size_t c = 0; c < 3; ++c) {
      out.normal[3 * o + c] = band.normal[4 * i + c];
      out.albedo[3 * o + c] = band.albedo[4 * i + c];
      out.trap[3 * o + c] = band.trap[4 * i + c];
    }
  }
}

}  // namespace fracaleido::render
