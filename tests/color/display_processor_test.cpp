#include "color/display_processor.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "color_test_support.h"
#include "core/color_math.h"

namespace fracaleido::color {
namespace {

using namespace color::testing;

DisplayProcessor builtinProcessor(const std::string& display, const std::string& view, const std::string& look = "",
                                  const std::string& inputSpace = "") {
  DisplayRequest request;
  request.display = flag(display, "--display");
  request.view = flag(view, "--view");
  if (!look.empty()) request.look = flag(look, "--look");
  const ColorConfig config = ColorConfig::builtin();
  return DisplayProcessor(config, resolveDisplayView(config, request, OutputKind::Image), inputSpace);
}

// Greys 0..1 in 1/64 steps, as RGB triplets.
std::vector<float> greyRamp() {
  std::vector<float> rgb;
  for (int i = 0; i <= 64; ++i) rgb.insert(rgb.end(), 3, static_cast<float>(i) / 64.0f);
  return rgb;
}

// OCIO's CPU processor uses fast pow approximations: a few 1e-5, far below a 16-bit code (1.5e-5)
// times the ten codes a display would need to show a difference.
constexpr float kCurveTolerance = 1e-4f;

TEST(DisplayProcessor, SrgbStandardIsTheIec61966Curve) {
  const DisplayProcessor processor = builtinProcessor("sRGB", "Standard");
  std::vector<float> rgb = greyRamp();
  const std::vector<float> linear = rgb;
  processor.apply(rgb, 0.0f);
  for (size_t i = 0; i < rgb.size(); ++i) EXPECT_NEAR(rgb[i], linearToSrgb(linear[i]), kCurveTolerance) << linear[i];
  std::vector<float> grey = {0.18f, 0.18f, 0.18f};
  processor.apply(grey, 0.0f);
  EXPECT_NEAR(grey[0], 0.461356f, kCurveTolerance);  // the sRGB curve: 0.18 -> 0.461356
}

TEST(DisplayProcessor, Rec1886StandardIsTheInverseOfGamma24) {
  const DisplayProcessor processor = builtinProcessor("Rec.1886", "Standard");
  std::vector<float> rgb = greyRamp();
  const std::vector<float> linear = rgb;
  processor.apply(rgb, 0.0f);
  for (size_t i = 0; i < rgb.size(); ++i)
    EXPECT_NEAR(rgb[i], std::pow(linear[i], 1.0f / 2.4f), kCurveTolerance) << linear[i];
}

TEST(DisplayProcessor, ExposureIsStopsOfSceneLinearLight) {
  const DisplayProcessor processor = builtinProcessor("sRGB", "Standard");
  std::vector<float> brighter = {0.1f, 0.2f, 0.05f}, doubled = {0.2f, 0.4f, 0.1f};
  processor.apply(brighter, 1.0f);
  processor.apply(doubled, 0.0f);
  for (size_t c = 0; c < 3; ++c) EXPECT_NEAR(brighter[c], doubled[c], 1e-6f);
  std::vector<float> darker = {0.4f, 0.4f, 0.4f}, quartered = {0.1f, 0.1f, 0.1f};
  processor.apply(darker, -2.0f);
  processor.apply(quartered, 0.0f);
  EXPECT_NEAR(darker[0], quartered[0], 1e-6f);
}

TEST(DisplayProcessor, ClampsToTheDisplayableRangeAndMapsNanToBlack) {
  const DisplayProcessor processor = builtinProcessor("sRGB", "Standard");
  std::vector<float> rgb = {4.0f, -0.5f, std::numeric_limits<float>::quiet_NaN()};
  processor.apply(rgb, 0.0f);
  EXPECT_EQ(rgb, (std::vector<float>{1.0f, 0.0f, 0.0f}));
}

// apply() hands OCIO a frame in pieces of 16384 pixels: 40000 pixels are three pieces, the last
// one partial, converted on as many threads as there are cores (up to 8), and every pixel must
// come out as if transformed alone.
TEST(DisplayProcessor, PiecesGiveEachPixelItsOwnValue) {
  const DisplayProcessor processor = builtinProcessor("sRGB", "ACES 1.0 - SDR Video");
  std::vector<float> frame;
  for (int i = 0; i < 40000; ++i)
    frame.insert(frame.end(), {static_cast<float>(i % 97) / 24.0f, static_cast<float>(i % 13) / 13.0f,
                               static_cast<float>(i) / 40000.0f});
  std::vector<float> alone = frame;
  processor.apply(frame, 0.5f);
  for (size_t i = 0; i < alone.size(); i += 3) processor.apply(std::span<float>(alone).subspan(i, 3), 0.5f);
  ASSERT_EQ(frame.size(), alone.size());
  for (size_t i = 0; i < frame.size(); ++i) ASSERT_EQ(frame[i], alone[i]) << "value " << i;
}

TEST(DisplayProcessor, RawViewPassesValuesThrough) {
  const DisplayProcessor processor = builtinProcessor("Rec.1886", "Raw");
  std::vector<float> rgb = {0.25f, 0.5f, 0.75f};
  processor.apply(rgb, 0.0f);
  EXPECT_EQ(rgb, (std::vector<float>{0.25f, 0.5f, 0.75f}));
}

TEST(DisplayProcessor, AcesViewRollsHighlightsOffInsteadOfClipping) {
  const DisplayProcessor processor = builtinProcessor("sRGB", "ACES 1.0 - SDR Video");
  std::vector<float> rgb;
  for (float v : {0.0f, 0.18f, 1.0f, 2.0f, 4.0f}) rgb.insert(rgb.end(), 3, v);
  processor.apply(rgb, 0.0f);
  EXPECT_NEAR(rgb[0], 0.0f, 2e-3f);
  // Mid grey lands darker than with the plain curve (0.46): the ACES tone scale's contrast.
  EXPECT_GT(rgb[3], 0.30f);
  EXPECT_LT(rgb[3], 0.42f);
  for (size_t i = 3; i + 3 < rgb.size(); i += 3) EXPECT_LT(rgb[i], rgb[i + 3]) << "monotonic";
  EXPECT_LT(rgb[12], 0.999f) << "4x diffuse white is not clipped";
  for (size_t i = 0; i < rgb.size(); i += 3) {
    EXPECT_NEAR(rgb[i], rgb[i + 1], 1e-4f) << "grey stays grey";
    EXPECT_NEAR(rgb[i], rgb[i + 2], 1e-4f);
  }
}

TEST(DisplayProcessor, InputSpaceIsConvertedFirst) {
  // White and grey map to themselves between ACES spaces and Rec.709 (the whites are adapted).
  const DisplayProcessor fromAcescg = builtinProcessor("sRGB", "Standard", "", "ACEScg");
  const DisplayProcessor fromWorking = builtinProcessor("sRGB", "Standard");
  EXPECT_EQ(fromAcescg.inputSpace(), "ACEScg");
  EXPECT_EQ(fromWorking.inputSpace(), "lin_rec709");
  std::vector<float> a = {0.18f, 0.18f, 0.18f}, b = a;
  fromAcescg.apply(a, 0.0f);
  fromWorking.apply(b, 0.0f);
  for (size_t c = 0; c < 3; ++c) EXPECT_NEAR(a[c], b[c], 1e-4f);
  // AP1's green primary is far outside Rec.709: it clips red and blue to 0 on an sRGB display.
  std::vector<float> green = {0.0f, 0.5f, 0.0f};
  fromAcescg.apply(green, 0.0f);
  EXPECT_EQ(green[0], 0.0f);
  EXPECT_GT(green[1], 0.7f);
}

TEST(DisplayProcessor, GamutCompressionLookPullsInOutOfGamutColoursOnly) {
  const DisplayProcessor plain = builtinProcessor("sRGB", "Standard", "", "ACEScg");
  const DisplayProcessor compressed =
      builtinProcessor("sRGB", "Standard", "ACES 1.3 Reference Gamut Compression", "ACEScg");
  std::vector<float> grey = {0.18f, 0.18f, 0.18f}, greyCompressed = grey;
  plain.apply(grey, 0.0f);
  compressed.apply(greyCompressed, 0.0f);
  EXPECT_NEAR(grey[0], greyCompressed[0], 1e-4f);
  // A red at AP1's edge (green and blue 4 % of red): the look moves it inwards, towards grey,
  // which on an sRGB display shows as more blue (0.09 -> 0.15).
  std::vector<float> edge = {0.5f, 0.02f, 0.02f}, edgeCompressed = edge;
  plain.apply(edge, 0.0f);
  compressed.apply(edgeCompressed, 0.0f);
  EXPECT_GT(edgeCompressed[2] - edge[2], 0.03f);
}

TEST(DisplayProcessor, StudioConfigTransformStartsFromItsWorkingSpace) {
  const ColorConfig config = studioConfig();
  const DisplayProcessor processor(config, resolveDisplayView(config, {}, OutputKind::Image));
  EXPECT_EQ(processor.inputSpace(), "ACEScg");
  EXPECT_EQ(processor.displayView().view, "ACES 1.0 - SDR Video");
  // The same view of the same grey as the built-in config's ACES view (both are the ACES 1.0 RRT + ODT).
  std::vector<float> grey = {0.18f, 0.18f, 0.18f}, builtinGrey = grey;
  processor.apply(grey, 0.0f);
  builtinProcessor("sRGB", "ACES 1.0 - SDR Video").apply(builtinGrey, 0.0f);
  EXPECT_NEAR(grey[0], builtinGrey[0], 1e-3f);
}

}  // namespace
}  // namespace fracaleido::color
