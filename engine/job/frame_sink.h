#pragma once
// Where rendered frames go: a small interface the render job writes through, so an image
// sequence and a video (the libav encoder, plugged in by the job) are interchangeable.
// Frames arrive in increasing frame order, one call per frame.
#include <filesystem>
#include <optional>
#include <string>

#include <glm/vec3.hpp>

#include "core/frame_buffers.h"
#include "job/color_setup.h"
#include "output/frame_pattern.h"
#include "output/image_writer.h"

namespace fracaleido::job {

// What a sink needs to know about a frame beyond its pixels (all from its FrameState).
struct FrameInfo {
  int frame = 0;
  double timeSeconds = 0;
  glm::vec3 backgroundLinear{0};  // scene-linear Rec.709, as the renderer shades
  float exposureStops = 0;
  double renderSeconds = 0;  // what the frame cost the device (its passes' GPU time; wall time without timestamps)
  std::optional<output::CameraMetadata> camera{};  // written into EXR frames
};

class FrameSink {
 public:
  virtual ~FrameSink() = default;
  // Takes the frame; may keep it. Throws Failure when it cannot be stored.
  virtual void consume(const FrameInfo& info, FrameBuffers&& buffers) = 0;
  // After the last frame: completes the output (a video's trailer). Throws Failure.
  virtual void finish() = 0;
};

// One image per frame, named by a FramePattern and written atomically (output::writeImage):
// EXR scene-linear in the colour config's working space, PNG/TIFF/JPEG through its display
// transform at the frame's exposure.
class ImageSequenceSink : public FrameSink {
 public:
  struct Settings {
    int displayBits = 0;      // --bit-depth; 0: the format's own
    std::string toolVersion;  // written into every image
    std::string timelineHash;
    std::string timelinePath;
    double fps = 0;  // the timeline's, into every image (encode plays the frames at it)
  };
  // `colors` must outlive the sink.
  ImageSequenceSink(output::FramePattern pattern, const ColorSetup& colors, Settings settings);

  void consume(const FrameInfo& info, FrameBuffers&& buffers) override;
  void finish() override {}

 private:
  output::FramePattern pattern_;
  const ColorSetup& colors_;
  Settings settings_;
};

}  // namespace fracaleido::job
