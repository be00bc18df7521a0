#include "render/readback.h"

#include "core/errors.h"

namespace fracaleido::render {
namespace {

bool hasAovs(const OutputTexels& band) { return !band.aovImages[0].empty(); }

size_t componentsOf(size_t row) { return static_cast<size_t>(kAovs[row].components()); }

void checkBand(const OutputTexels& band, const FrameBuffers& out) {
  const size_t texels = band.color.size();
  if (texels % 4 != 0 || out.rgba.size() + texels > 4 * out.pixelCount())
    throw InternalError("appendOutputRows: the band runs past the frame");
  if (!hasAovs(band)) return;
  for (std::span<const float> image : band.aovImages)
    if (image.size() != texels) throw InternalError("appendOutputRows: the output images' bands differ in size");
  for (size_t row = 0; row < kAovs.size(); ++row)
    if (out.aovs[row].size() != componentsOf(row) * (out.rgba.size() / 4))
      throw InternalError("appendOutputRows: a band with AOVs after bands without them");
}

}  // namespace

void reserveOutputPlanes(FrameBuffers& out, bool aovs) {
  const size_t pixels = out.pixelCount();
  out.rgba.clear();
  out.rgba.reserve(4 * pixels);
  if (!aovs) return;
  for (size_t row = 0; row < kAovs.size(); ++row) out.aovs[row].reserve(componentsOf(row) * pixels);
}

void appendOutputRows(const OutputTexels& band, FrameBuffers& out) {
  checkBand(band, out);
  const size_t start = out.rgba.size() / 4, pixels = band.color.size() / 4;
  out.rgba.insert(out.rgba.end(), band.color.begin(), band.color.end());
  if (!hasAovs(band)) return;
  // Each row's components, from its image's texels, after the pixels the planes hold.
  for (size_t row = 0; row < kAovs.size(); ++row) {
    const size_t n = componentsOf(row), first = static_cast<size_t>(kAovs[row].component);
    const std::span<const float> texels = band.aovImages[static_cast<size_t>(kAovs[row].image)];
    std::vector<float>& plane = out.aovs[row];
    plane.resize(n * (start + pixels));
    float* to = plane.data() + n * start;
    for (size_t i = 0; i < pixels; ++i)
      for (size_t c = 0; c < n; ++c) to[n * i + c] = texels[4 * i + first + c];
  }
}

}  // namespace fracaleido::render
