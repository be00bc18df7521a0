// The contact sheet's geometry (contact_sheet.h): arithmetic only; the drawing, through
// OpenImageIO, is in contact_sheet.cpp.
#include <algorithm>
#include <cmath>
#include <string>

#include "core/errors.h"
#include "output/contact_sheet.h"

namespace fracaleido::output {
namespace {

constexpr int kMinThumbWidth = 160;
constexpr int kMaxThumbWidth = 320;
constexpr int kGap = 6;

}  // namespace

ContactSheetLayout contactSheetLayout(int count, int imageWidth, int imageHeight, int labelLines) {
  if (count < 1 || imageWidth < 1 || imageHeight < 1 || labelLines < 0)
    throw InternalError("contactSheetLayout: " + std::to_string(count) + " images of " + std::to_string(imageWidth) +
                        "x" + std::to_string(imageHeight));
  ContactSheetLayout layout;
  layout.columns = static_cast<int>(std::ceil(std::sqrt(static_cast<double>(count))));
  layout.rows = (count + layout.columns - 1) / layout.columns;
  layout.thumbWidth = std::clamp(imageWidth, kMinThumbWidth, kMaxThumbWidth);
  layout.thumbHeight =
      std::max(1, static_cast<int>(std::lround(static_cast<double>(imageHeight) * layout.thumbWidth / imageWidth)));
  layout.labelHeight =
      labelLines > 0 ? labelLines * ContactSheetLayout::kLineHeight + ContactSheetLayout::kLabelPadding : 0;
  layout.gap = kGap;
  layout.width = layout.columns * (layout.thumbWidth + kGap) + kGap;
  layout.height = layout.rows * (layout.thumbHeight + layout.labelHeight + kGap) + kGap;
  return layout;
}

}  // namespace fracaleido::output
