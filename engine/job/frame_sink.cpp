#include "job/frame_sink.h"

#include <utility>

namespace fracaleido::job {

ImageSequenceSink::ImageSequenceSink(output::FramePattern pattern, const ColorSetup& colors, Settings settings)
    : pattern_(std::move(pattern)), colors_(colors), settings_(std::move(settings)) {}

void ImageSequenceSink::consume(const FrameInfo& info, FrameBuffers&& buffers) {
  colors_.toWorkingSpace(buffers);
  output::ImageWriteSettings write;
  write.backgroundLinear = colors_.toWorkingSpace(info.backgroundLinear);
  write.display = colors_.displayTransform(info.exposureStops);
  write.displayBits = settings_.displayBits;
  write.sceneColorSpace = colors_.sceneColorSpace();
  write.metadata = {settings_.toolVersion, settings_.timelineHash, settings_.timelinePath, info.frame,
                    info.timeSeconds};
  output::writeImage(pattern_.pathFor(info.frame), buffers, write);
}

}  // namespace fracaleido::job
