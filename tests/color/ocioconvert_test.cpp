// The real tool as the client: OpenColorIO's own ocioconvert, applied to our EXR with the same
// config and display/view, must give the pixels of our PNG (docs/color.md: one transform, applied
// once at the end, is the OCIO display/view transform and nothing else).
#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <string>
#include <vector>

#include "../output/scratch_dir.h"
#include "color/builtin_config.h"
#include "color/display_processor.h"
#include "color_test_support.h"
#include "output/image_writer.h"

namespace fracaleido::color {
namespace {

namespace fs = std::filesystem;
using namespace color::testing;
using output::testing::ScratchDir;

constexpr int kWidth = 48;
constexpr int kHeight = 24;

// Scene-linear, premultiplied: a ramp from black to 4x diffuse white across, hues down, with
// misses (A = 0) and edge pixels (A = 0.5) so that compositing is part of what is compared.
FrameBuffers testFrame() {
  FrameBuffers frame;
  frame.width = kWidth;
  frame.height = kHeight;
  for (int y = 0; y < kHeight; ++y) {
    for (int x = 0; x < kWidth; ++x) {
      const float level = 4.0f * static_cast<float>(x * x) / static_cast<float>((kWidth - 1) * (kWidth - 1));
      const float hue = static_cast<float>(y) / static_cast<float>(kHeight);
      const float a = (x + y) % 7 == 0 ? 0.0f : ((x * y) % 5 == 0 ? 0.5f : 1.0f);
      const float r = level * (0.5f + 0.5f * std::cos(6.2832f * hue));
      const float g = level * (0.5f + 0.5f * std::cos(6.2832f * (hue - 0.33f)));
      const float b = level * (0.5f + 0.5f * std::cos(6.2832f * (hue - 0.67f)));
      frame.rgba.insert(frame.rgba.end(), {r * a, g * a, b * a, a});
      frame.aovs[aov::kDepth].push_back(a > 0 ? 2.0f : std::numeric_limits<float>::infinity());
      frame.aovs[aov::kNormal].insert(frame.aovs[aov::kNormal].end(), {0.0f, 0.0f, a > 0 ? 1.0f : 0.0f});
      frame.aovs[aov::kSteps].push_back(10.0f);
    }
  }
  return frame;
}

std::vector<float> readRgb(const fs::path& path) {
  auto in = OIIO::ImageInput::open(path.string());
  EXPECT_TRUE(in) << OIIO::geterror();
  if (!in) return {};
  const OIIO::ImageSpec& spec = in->spec();
  std::vector<float> all(spec.image_pixels() * size_t(spec.nchannels));
  EXPECT_TRUE(in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, all.data()));
  std::vector<float> rgb;
  for (size_t i = 0; i < spec.image_pixels(); ++i)
    for (size_t c = 0; c < 3; ++c) rgb.push_back(std::clamp(all[i * size_t(spec.nchannels) + c], 0.0f, 1.0f));
  return rgb;
}

float largestDifference(const std::vector<float>& a, const std::vector<float>& b) {
  EXPECT_EQ(a.size(), b.size());
  float largest = 0;
  for (size_t i = 0; i < std::min(a.size(), b.size()); ++i) largest = std::max(largest, std::abs(a[i] - b[i]));
  return largest;
}

struct Case {
  const char* display;
  const char* view;
};

class OcioconvertTest : public ::testing::TestWithParam<Case> {
 protected:
  void SetUp() override {
    std::ofstream(config_) << builtinConfigText();
    const ColorConfig builtin = ColorConfig::builtin();
    DisplayRequest request;
    request.display = flag(GetParam().display, "--display");
    request.view = flag(GetParam().view, "--view");
    const DisplayProcessor processor(builtin, resolveDisplayView(builtin, request, OutputKind::Image));

    output::ImageWriteSettings settings;  // black background: the EXR's premultiplied RGB is the composite
    settings.display.encode = [processor](std::span<float> rgb) { processor.apply(rgb, 0.0f); };
    settings.display.colorSpace = processor.displayView().colorSpace;
    output::writeImage(dir_ / "frame.exr", frame_, settings);
    output::writeImage(dir_ / "frame8.png", frame_, settings);
    settings.displayBits = 16;
    output::writeImage(dir_ / "frame16.png", frame_, settings);
  }

  // ocioconvert's float result for our EXR. ocioconvert 2.1 takes 3 or 4 channels only, so
  // oiiotool first copies R G B A out of the AOVs (an exact copy of the half values).
  std::vector<float> ocioconvert() const {
    const fs::path rgba = dir_ / "rgba.exr", result = dir_ / "ocioconvert.exr";
    const std::string extract =
        "oiiotool '" + (dir_ / "frame.exr").string() + "' --ch R,G,B,A -o '" + rgba.string() + "' >/dev/null 2>&1";
    EXPECT_EQ(std::system(extract.c_str()), 0) << extract;
    const std::string convert = "OCIO='" + config_.string() + "' ocioconvert --view '" + rgba.string() +
                                "' lin_rec709 '" + result.string() + "' '" + GetParam().display + "' '" +
                                GetParam().view + "' >/dev/null 2>&1";
    EXPECT_EQ(std::system(convert.c_str()), 0) << convert;
    return readRgb(result);
  }

  ScratchDir dir_;
  fs::path config_ = dir_ / "fracaleido.ocio";
  FrameBuffers frame_ = testFrame();
};

TEST_P(OcioconvertTest, GivesOurPngWithinOneCode) {
  const std::vector<float> reference = ocioconvert();
  // 8-bit: the ordered dither moves each value by at most 15.5/16 of a code (measured 0.97).
  EXPECT_LE(largestDifference(readRgb(dir_ / "frame8.png"), reference), 1.0f / 255.0f);
  // 16-bit (rounded): what is left is the EXR's half floats (ocioconvert reads and writes half)
  // seen through the steep start of the Rec.1886 curve; measured 0.04 codes, 0.32 for Rec.1886 ACES.
  EXPECT_LE(largestDifference(readRgb(dir_ / "frame16.png"), reference), 0.5f / 255.0f);
}

INSTANTIATE_TEST_SUITE_P(BuiltinConfig, OcioconvertTest,
                         ::testing::Values(Case{"sRGB", "Standard"}, Case{"sRGB", "ACES 1.0 - SDR Video"},
                                           Case{"Rec.1886", "Standard"}, Case{"Rec.1886", "ACES 1.0 - SDR Video"}),
                         [](const ::testing::TestParamInfo<Case>& param) {
                           std::string name = std::string(param.param.display) + "_" + param.param.view;
                           for (char& c : name)
                             if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                           return name;
                         });

}  // namespace
}  // namespace fracaleido::color
