#include "job/video_sink.h"

namespace fracaleido::job {

VideoSink::VideoSink(const std::filesystem::path& path, const output::VideoOptions& options, const ColorSetup& colors)
    : colors_(colors), writer_(path, options) {}

void VideoSink::consume(const FrameInfo& info, FrameBuffers&& buffers) {
  colors_.toWorkingSpace(buffers);
  writer_.pushFrame(output::toDisplayFrame(buffers, colors_.toWorkingSpace(info.backgroundLinear),
                                           colors_.displayTransform(info.exposureStops)));
}

void VideoSink::finish() { writer_.finish(); }

}  // namespace fracaleido::job
