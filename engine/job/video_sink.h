#pragma once
// `fracaleido render T.yaml -o film.mp4`: frames go straight into the libav encoder as they are
// rendered (never all held), through the colour config's display transform at each frame's
// exposure. The encoder runs on its own thread (output::VideoWriter), so encoding frame N
// overlaps rendering frame N+1.
#include <filesystem>

#include "job/frame_sink.h"
#include "output/video_writer.h"

namespace fracaleido::job {

class VideoSink : public FrameSink {
 public:
  // `colors` (made for OutputKind::Video) must outlive the sink. Opens the encoder.
  VideoSink(const std::filesystem::path& path, const output::VideoOptions& options, const ColorSetup& colors);

  void consume(const FrameInfo& info, FrameBuffers&& buffers) override;
  void finish() override;

 private:
  const ColorSetup& colors_;
  output::VideoWriter writer_;
};

}  // namespace fracaleido::job
