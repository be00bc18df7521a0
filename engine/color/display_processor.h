#pragma once
// The one colour transform at the end of the pipeline: scene-linear pixels (background already
// composited) -> the OCIO display/view transform (with an optional look) -> display-encoded
// values in 0..1. Exposure is applied first, in scene-linear. docs/color.md.
#include <memory>
#include <span>
#include <string>

#include "color/config.h"
#include "color/display_view.h"

namespace fracaleido::color {

class DisplayProcessor {
 public:
  // `inputSpace` is the colour space of the pixels; "" means the config's working space, what the
  // renderer produces. A transform that the config cannot build (a studio config whose LUT file
  // is missing) is reported at the config's origin.
  DisplayProcessor(const ColorConfig& config, const DisplayView& view, const std::string& inputSpace = "");

  // In place, on interleaved RGB triplets: multiplies by 2^exposureStops, applies the transform,
  // then clamps to the displayable 0..1 (NaN becomes 0). Each pixel on its own, in pieces of
  // 16384 pixels (so OCIO's scratch memory stays small). Thread-safe: one processor may serve
  // several threads at once.
  void apply(std::span<float> rgb, float exposureStops) const;

  const DisplayView& displayView() const;
  const std::string& inputSpace() const;

 private:
  struct Impl;
  std::shared_ptr<const Impl> impl_;
};

}  // namespace fracaleido::color
