#pragma once
// Pictures for the preview page: the device, and a frame renderer per picture size (the quick
// quarter-size one and the full preview size stay warm side by side), remade only when the
// operator stack changes (a recompile, which the page shows as "compiling").
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <utility>
#include <vector>

#include <glm/vec2.hpp>

#include "job/still_job.h"
#include "render/frame_renderer.h"
#include "timeline/timeline.h"

namespace fracaleido::preview {

struct PreviewImage {
  int width = 0;
  int height = 0;
  std::vector<uint8_t> rgb;  // display-encoded 8-bit RGB through the timeline's display/view, top row first
  double renderSeconds = 0;  // the render alone
  bool compiled = false;     // shaders were built for this one (a new operator stack)
};

class PreviewRenderer {
 public:
  explicit PreviewRenderer(const job::DeviceChoice& device);
  ~PreviewRenderer();

  // `timeline` at `timeSeconds`, `size` pixels, `samples` anti-aliasing samples (1..64); the
  // timeline's own samples and resolution are not used. Throws InputError for a value that is bad
  // at that time, Failure for the device.
  PreviewImage render(const timeline::Timeline& timeline, double timeSeconds, glm::ivec2 size, int samples);

 private:
  struct Device;
  std::unique_ptr<Device> device_;
};

}  // namespace fracaleido::preview
