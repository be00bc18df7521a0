#include "job/frame_sink.h"

#include "core/errors.h"
#include "output/image_reader.h"

#include <utility>

namespace fracaleido::job {

ImageSequenceSink::ImageSequenceSink(output::FramePattern pattern, const ColorSetup& colors, Settings settings)
    : pattern_(std::move(pattern)), colors_(colors), settings_(std::move(settings)) {}

void ImageSequenceSink::consume(const FrameInfo& info, FrameBuffers&& buffers) {
  colors_.toWorkingSpace(buffers);
  const std::filesystem::path path = pattern_.pathFor(info.frame);
  output::writeImage(path, buffers,
                     imageWriteSettings(colors_, info.backgroundLinear, info.exposureStops, settings_.displayBits,
                                        {settings_.toolVersion, settings_.timelineHash, settings_.timelinePath,
                                         info.frame, info.timeSeconds, settings_.fps, info.camera}));
  // Exit 0 promises every frame is there and readable (a farm checks files, then trusts
  // them): read the header back from its final name, with the size it must have.
  output::ImageInfo written;
  try {
    written = output::readImageInfo(path);
  } catch (const InputError& e) {  // bad input when a user names the file; here, our own failure
    throw Failure("frame " + std::to_string(info.frame) + " does not read back: " + e.what());
  }
  if (written.width != buffers.width || written.height != buffers.height)
    throw Failure("frame " + std::to_string(info.frame) + " reads back as " + std::to_string(written.width) + "x" +
                  std::to_string(written.height) + " from '" + path.string() + "', not " +
                  std::to_string(buffers.width) + "x" + std::to_string(buffers.height));
}

}  // namespace fracaleido::job
