#pragma once
// A contact sheet: display-referred images (a sweep's variants) as a grid of thumbnails, each
// labelled with lines of text below it, for choosing between them (docs/sweeps.md).
// OpenImageIO draws the text with a TrueType font file; its built-in default font is not
// packaged on Debian, so the caller names one (fonts-dejavu-core: kDefaultContactSheetFont).
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "output/display_frame.h"
#include "output/image_writer.h"

namespace fracaleido::output {

inline constexpr const char* kDefaultContactSheetFont = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";

// Where everything goes, in pixels. Columns: ceil(sqrt(count)), rows as needed, filled row
// by row. A thumbnail keeps its image's aspect at a width of the image's own clamped to
// 160..320 (small renders are enlarged so their labels fit); below it, a band of 16 pixels
// per label line plus 4 (none without labels); 6 pixels between and around the cells.
struct ContactSheetLayout {
  static constexpr int kLineHeight = 16;   // per label line
  static constexpr int kLabelPadding = 4;  // added to a label band
  int columns = 0, rows = 0;
  int thumbWidth = 0, thumbHeight = 0;
  int labelHeight = 0;  // the text band below each thumbnail
  int gap = 0;
  int width = 0, height = 0;  // the whole sheet

  int cellX(int index) const { return gap + (index % columns) * (thumbWidth + gap); }
  int cellY(int index) const { return gap + (index / columns) * (thumbHeight + labelHeight + gap); }
};

ContactSheetLayout contactSheetLayout(int count, int imageWidth, int imageHeight, int labelLines);

struct ContactSheetEntry {
  std::filesystem::path image;     // PNG, TIFF or JPEG (display-referred)
  std::vector<std::string> label;  // lines under the thumbnail
};

struct ContactSheetSettings {
  // The TrueType font for the labels; nullopt: a sheet without labels (and without the band).
  std::optional<std::filesystem::path> font;
  DisplayTransform display;  // the images' colour space name and encoding (for the PNG's tags)
  ImageMetadata metadata;
};

// Reads every image (all are shown at the first one's aspect), draws the grid on a dark grey
// ground and writes it atomically to `path` (PNG, TIFF or JPEG). Failure when an image does not
// read or the font cannot be used; InternalError for no entries.
ContactSheetLayout writeContactSheet(const std::filesystem::path& path, const std::vector<ContactSheetEntry>& entries,
                                     const ContactSheetSettings& settings);

}  // namespace fracaleido::output
