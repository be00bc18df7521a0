#include "color/display_processor.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <exception>
#include <mutex>
#include <system_error>
#include <thread>
#include <vector>

#include "color/config_impl.h"

namespace fracaleido::color {
namespace {

OCIO::ConstCPUProcessorRcPtr buildProcessor(const ColorConfig& config, const DisplayView& view,
                                            const std::string& inputSpace) {
  OCIO::DisplayViewTransformRcPtr displayView = OCIO::DisplayViewTransform::Create();
  displayView->setSrc(inputSpace.c_str());
  displayView->setDisplay(view.display.c_str());
  displayView->setView(view.view.c_str());
  // OCIO's viewing pipeline applies a look before the view (replacing the view's own looks).
  OCIO::LegacyViewingPipelineRcPtr pipeline = OCIO::LegacyViewingPipeline::Create();
  pipeline->setDisplayViewTransform(displayView);
  if (!view.look.empty()) {
    pipeline->setLooksOverrideEnabled(true);
    pipeline->setLooksOverride(view.look.c_str());
  }
  return pipeline->getProcessor(config.impl().config)->getOptimizedCPUProcessor(OCIO::OPTIMIZATION_DEFAULT);
}

}  // namespace

struct DisplayProcessor::Impl {
  DisplayView view;
  std::string inputSpace;
  OCIO::ConstCPUProcessorRcPtr processor;
};

DisplayProcessor::DisplayProcessor(const ColorConfig& config, const DisplayView& view, const std::string& inputSpace) {
  auto impl = std::make_shared<Impl>();
  impl->view = view;
  impl->inputSpace = inputSpace.empty() ? config.workingSpace().name : inputSpace;
  try {
    impl->processor = buildProcessor(config, view, impl->inputSpace);
  } catch (const OCIO::Exception& e) {
    const std::string message = "cannot build the transform from '" + impl->inputSpace + "' to display '" +
                                view.display + "', view '" + view.view + "': " + e.what();
    if (config.isBuiltin()) throw InternalError("internal error: the built-in config: " + message);
    config.source().origin.fail(message);
  }
  impl_ = std::move(impl);
}

void DisplayProcessor::apply(std::span<float> rgb, float exposureStops) const {
  // OCIO's CPU processor converts each scanline it is given into RGBA float buffers of that
  // scanline's width (three of them): handed a whole 4K frame as one line it allocated 398 MB.
  // Pieces of 16384 pixels keep those buffers (and each piece) within the caches. Every
  // operation here is per pixel, so the pieces change no value.
  constexpr size_t kPiecePixels = 16384;
  const float gain = std::exp2(exposureStops);
  const size_t pixels = rgb.size() / 3, pieces = (pixels + kPiecePixels - 1) / kPiecePixels;
  const auto convert = [&](size_t index) {
    const size_t first = index * kPiecePixels;
    const std::span<float> piece = rgb.subspan(3 * first, 3 * std::min(kPiecePixels, pixels - first));
    if (exposureStops != 0.0f)
      for (float& value : piece) value *= gain;
    OCIO::PackedImageDesc image(piece.data(), static_cast<long>(piece.size() / 3), 1, 3);
    impl_->processor->apply(image);  // const and thread-safe (OCIO's CPUProcessor)
    for (float& value : piece) value = value > 0.0f ? std::min(value, 1.0f) : 0.0f;  // also NaN -> 0
  };
  // The pieces on every core: a still's colour pass is in the serial tail after its render
  // (on one core OCIO was a fifth of a PNG still's tail), and a sequence's writer thread is
  // done sooner too.
  constexpr size_t kMaxThreads = 8;
  const size_t threads =
      std::min({static_cast<size_t>(std::max(1u, std::thread::hardware_concurrency())), pieces, kMaxThreads});
  std::atomic<size_t> next{0};
  std::mutex failureMutex;
  std::exception_ptr failure;
  const auto work = [&] {
    try {
      for (size_t index = next++; index < pieces; index = next++) convert(index);
    } catch (...) {
      const std::lock_guard lock(failureMutex);
      if (!failure) failure = std::current_exception();
      next = pieces;  // the other threads stop after their piece
    }
  };
  std::vector<std::thread> helpers;
  for (size_t t = 1; t < threads; ++t) {
    try {
      helpers.emplace_back(work);
    } catch (const std::system_error&) {
      break;  // no thread to be had: fewer of them do it
    }
  }
  work();
  for (std::thread& helper : helpers) helper.join();
  if (failure) std::rethrow_exception(failure);
}

const DisplayView& DisplayProcessor::displayView() const { return impl_->view; }
const std::string& DisplayProcessor::inputSpace() const { return impl_->inputSpace; }

}  // namespace fracaleido::color
