#include "output/contact_sheet.h"

#include <gtest/gtest.h>

#include "core/errors.h"
#include "output/image_reader.h"
#include "scratch_dir.h"

namespace fracaleido::output {
namespace {

using testing::ScratchDir;

DisplayTransform srgbTags() { return {nullptr, "sRGB - Display", DisplayEncoding::Srgb}; }

// A flat image of one colour.
std::filesystem::path writeFlat(const ScratchDir& dir, const std::string& name, int w, int h, float r, float g,
                                float b) {
  DisplayFrame frame{w, h, {}};
  for (size_t i = 0; i < frame.pixelCount(); ++i) frame.rgb.insert(frame.rgb.end(), {r, g, b});
  const std::filesystem::path path = dir / name;
  writeDisplayImage(path, frame, srgbTags(), 0, {});
  return path;
}

const float* pixel(const DisplayFrame& f, int x, int y) {
  return &f.rgb[(static_cast<size_t>(y) * static_cast<size_t>(f.width) + static_cast<size_t>(x)) * 3];
}

TEST(ContactSheetLayout, GridFromTheCount) {
  // 5 images: 3 columns, 2 rows; 32x18 thumbnails enlarged to 160x90; 2 label lines: 36 px.
  const ContactSheetLayout five = contactSheetLayout(5, 32, 18, 2);
  EXPECT_EQ(five.columns, 3);
  EXPECT_EQ(five.rows, 2);
  EXPECT_EQ(five.thumbWidth, 160);
  EXPECT_EQ(five.thumbHeight, 90);
  EXPECT_EQ(five.labelHeight, 36);
  EXPECT_EQ(five.width, 3 * 160 + 4 * 6);
  EXPECT_EQ(five.height, 2 * (90 + 36) + 3 * 6);
  EXPECT_EQ(five.cellX(4), 6 + 166);
  EXPECT_EQ(five.cellY(4), 6 + 132);

  const ContactSheetLayout nine = contactSheetLayout(9, 1280, 720, 0);  // shrunk to 320 wide, no labels
  EXPECT_EQ(nine.columns, 3);
  EXPECT_EQ(nine.rows, 3);
  EXPECT_EQ(nine.thumbWidth, 320);
  EXPECT_EQ(nine.thumbHeight, 180);
  EXPECT_EQ(nine.labelHeight, 0);
  EXPECT_EQ(contactSheetLayout(10, 200, 100, 1).columns, 4);
  EXPECT_EQ(contactSheetLayout(10, 200, 100, 1).rows, 3);
  EXPECT_EQ(contactSheetLayout(1, 200, 100, 1).width, 212);
}

TEST(ContactSheet, ThumbnailsInOrderWithLabels) {
  const ScratchDir dir;
  const float colours[5][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 1, 0}, {0, 1, 1}};
  std::vector<ContactSheetEntry> entries;
  for (int i = 0; i < 5; ++i)
    entries.push_back(
        {writeFlat(dir, "v" + std::to_string(i) + ".png", 32, 18, colours[i][0], colours[i][1], colours[i][2]),
         {"#" + std::to_string(i) + " scale = 1.8", "min_radius2 = 0.1"}});
  ContactSheetSettings settings{std::filesystem::path(kDefaultContactSheetFont), srgbTags(), {}};
  const std::filesystem::path out = dir / "sheet.png";
  const ContactSheetLayout layout = writeContactSheet(out, entries, settings);

  const DisplayFrame sheet = readDisplayImage(out);
  ASSERT_EQ(sheet.width, 504);
  ASSERT_EQ(sheet.height, 270);
  for (int i = 0; i < 5; ++i) {
    const float* centre = pixel(sheet, layout.cellX(i) + 80, layout.cellY(i) + 45);
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(centre[c], colours[i][c], 1.0f / 255) << "thumbnail " << i;
    // The label band has text: bright pixels on the dark ground.
    int bright = 0;
    for (int y = layout.cellY(i) + 90; y < layout.cellY(i) + 90 + layout.labelHeight; ++y)
      for (int x = layout.cellX(i); x < layout.cellX(i) + 160; ++x) bright += pixel(sheet, x, y)[0] > 0.5f ? 1 : 0;
    EXPECT_GT(bright, 50) << "label of " << i;
  }
  // The sixth cell is empty ground.
  EXPECT_NEAR(pixel(sheet, layout.cellX(5) + 80, layout.cellY(5) + 45)[0], 0.12f, 1.0f / 255);
  EXPECT_EQ(dir.names(), (std::vector<std::string>{"sheet.png", "v0.png", "v1.png", "v2.png", "v3.png", "v4.png"}));
}

TEST(ContactSheet, WithoutAFontNoLabelBand) {
  const ScratchDir dir;
  std::vector<ContactSheetEntry> entries;
  for (int i = 0; i < 2; ++i)
    entries.push_back({writeFlat(dir, "v" + std::to_string(i) + ".png", 400, 200, 1, 1, 1), {"x"}});
  const std::filesystem::path out = dir / "sheet.png";
  writeContactSheet(out, entries, {std::nullopt, srgbTags(), {}});
  const ImageInfo info = readImageInfo(out);
  EXPECT_EQ(info.width, 2 * 320 + 3 * 6);
  EXPECT_EQ(info.height, 160 + 2 * 6);
}

TEST(ContactSheet, ABadFontIsAFailureAndWritesNothing) {
  const ScratchDir dir;
  const std::vector<ContactSheetEntry> entries{{writeFlat(dir, "v.png", 32, 18, 1, 1, 1), {"x"}}};
  try {
    writeContactSheet(dir / "sheet.png", entries, {dir / "v.png", srgbTags(), {}});
    FAIL() << "no error";
  } catch (const Failure& e) {
    EXPECT_EQ(std::string(e.what()).substr(0, 40), "contact sheet: cannot draw the labels wi");
  }
  EXPECT_EQ(dir.names(), std::vector<std::string>{"v.png"});
}

}  // namespace
}  // namespace fracaleido::output
