#include "color/display_processor.h"

#include <algorithm>
#include <cmath>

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
  if (exposureStops != 0.0f) {
    const float gain = std::exp2(exposureStops);
    for (float& value : rgb) value *= gain;
  }
  const auto pixels = static_cast<long>(rgb.size() / 3);
  if (pixels > 0) {
    OCIO::PackedImageDesc image(rgb.data(), pixels, 1, 3);
    impl_->processor->apply(image);
  }
  for (float& value : rgb) value = value > 0.0f ? std::min(value, 1.0f) : 0.0f;  // also NaN -> 0
}

const DisplayView& DisplayProcessor::displayView() const { return impl_->view; }
const std::string& DisplayProcessor::inputSpace() const { return impl_->inputSpace; }

}  // namespace fracaleido::color
