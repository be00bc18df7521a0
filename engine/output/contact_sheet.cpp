#include "output/contact_sheet.h"

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>

#include <algorithm>
#include <cmath>

#include "core/errors.h"
#include "output/image_reader.h"

namespace fracaleido::output {
namespace {

constexpr int kFontSize = 12;
constexpr int kLineHeight = ContactSheetLayout::kLineHeight;
constexpr int kLabelPadding = ContactSheetLayout::kLabelPadding;
constexpr float kGround[3] = {0.12f, 0.12f, 0.12f};
constexpr float kText[3] = {0.92f, 0.92f, 0.92f};

OIIO::ImageBuf thumbnailOf(const std::filesystem::path& path, const ContactSheetLayout& layout) {
  DisplayFrame image;
  try {
    image = readDisplayImage(path);
  } catch (const InputError& e) {  // the sweep wrote it: not reading back is our failure
    throw Failure("contact sheet: " + std::string(e.what()));
  }
  const OIIO::ImageBuf source(OIIO::ImageSpec(image.width, image.height, 3, OIIO::TypeDesc::FLOAT), image.rgb.data());
  // resize picks a filter fit for the scale (blackman-harris, wider when shrinking a lot).
  OIIO::ImageBuf thumb =
      OIIO::ImageBufAlgo::resize(source, "", 0, OIIO::ROI(0, layout.thumbWidth, 0, layout.thumbHeight));
  if (thumb.has_error()) throw Failure("contact sheet: cannot scale '" + path.string() + "': " + thumb.geterror());
  return thumb;
}

}  // namespace

ContactSheetLayout writeContactSheet(const std::filesystem::path& path, const std::vector<ContactSheetEntry>& entries,
                                     const ContactSheetSettings& settings) {
  if (entries.empty()) throw InternalError("writeContactSheet: no images");
  size_t lines = 0;
  if (settings.font)
    for (const ContactSheetEntry& entry : entries) lines = std::max(lines, entry.label.size());
  const ImageInfo first = readImageInfo(entries.front().image);
  const ContactSheetLayout layout =
      contactSheetLayout(static_cast<int>(entries.size()), first.width, first.height, static_cast<int>(lines));

  OIIO::ImageBuf sheet(OIIO::ImageSpec(layout.width, layout.height, 3, OIIO::TypeDesc::FLOAT));
  OIIO::ImageBufAlgo::fill(sheet, kGround);
  for (size_t i = 0; i < entries.size(); ++i) {
    const int x = layout.cellX(static_cast<int>(i)), y = layout.cellY(static_cast<int>(i));
    const OIIO::ImageBuf thumb = thumbnailOf(entries[i].image, layout);
    if (!OIIO::ImageBufAlgo::paste(sheet, x, y, 0, 0, thumb))
      throw Failure("contact sheet: cannot place '" + entries[i].image.string() + "': " + sheet.geterror());
    if (!settings.font) continue;
    // Clipped to the cell: a long label is cut rather than drawn over its neighbour.
    const OIIO::ROI band(x, x + layout.thumbWidth, y + layout.thumbHeight, y + layout.thumbHeight + layout.labelHeight);
    for (size_t line = 0; line < entries[i].label.size(); ++line) {
      const int baseline = y + layout.thumbHeight + kLabelPadding / 2 + static_cast<int>(line + 1) * kLineHeight - 4;
      if (!OIIO::ImageBufAlgo::render_text(sheet, x + 2, baseline, entries[i].label[line], kFontSize,
                                           settings.font->string(), kText, OIIO::ImageBufAlgo::TextAlignX::Left,
                                           OIIO::ImageBufAlgo::TextAlignY::Baseline, 0, band))
        throw Failure("contact sheet: cannot draw the labels with the font '" + settings.font->string() +
                      "': " + sheet.geterror());
    }
  }
  DisplayFrame pixels{layout.width, layout.height, {}};
  pixels.rgb.resize(pixels.pixelCount() * 3);
  if (!sheet.get_pixels(OIIO::ROI::All(), OIIO::TypeDesc::FLOAT, pixels.rgb.data()))
    throw Failure("contact sheet: " + sheet.geterror());
  writeDisplayImage(path, pixels, settings.display, 0, settings.metadata);
  return layout;
}

}  // namespace fracaleido::output
