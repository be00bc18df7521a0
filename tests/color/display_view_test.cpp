#include "color/display_view.h"

#include <gtest/gtest.h>

#include "color_test_support.h"
#include "core/errors.h"

namespace fracaleido::color {
namespace {

using namespace color::testing;

TEST(ResolveDisplayView, BuiltinDefaultsAreSrgbForImagesAndRec1886ForVideo) {
  const ColorConfig config = ColorConfig::builtin();
  const DisplayView image = resolveDisplayView(config, {}, OutputKind::Image);
  EXPECT_EQ(image.display, "sRGB");
  EXPECT_EQ(image.view, "Standard");
  EXPECT_EQ(image.look, "");
  EXPECT_EQ(image.colorSpace, "sRGB - Display");
  EXPECT_EQ(image.encoding, DisplayEncoding::Srgb);

  const DisplayView video = resolveDisplayView(config, {}, OutputKind::Video);
  EXPECT_EQ(video.display, "Rec.1886");
  EXPECT_EQ(video.view, "Standard");
  EXPECT_EQ(video.colorSpace, "Rec.1886 Rec.709 - Display");
  EXPECT_EQ(video.encoding, DisplayEncoding::Bt1886);
}

TEST(ResolveDisplayView, AskedNamesWin) {
  DisplayRequest request;
  request.display = flag("sRGB", "--display");
  request.view = key("ACES 1.0 - SDR Video", "color_management.view");
  request.look = flag("ACES 1.3 Reference Gamut Compression", "--look");
  const DisplayView chosen = resolveDisplayView(ColorConfig::builtin(), request, OutputKind::Video);
  EXPECT_EQ(chosen.display, "sRGB");
  EXPECT_EQ(chosen.view, "ACES 1.0 - SDR Video");
  EXPECT_EQ(chosen.look, "ACES 1.3 Reference Gamut Compression");
  EXPECT_EQ(chosen.encoding, DisplayEncoding::Srgb);
}

TEST(ResolveDisplayView, RawViewEndsInTheDataSpace) {
  DisplayRequest request;
  request.view = flag("Raw", "--view");
  const DisplayView raw = resolveDisplayView(ColorConfig::builtin(), request, OutputKind::Image);
  EXPECT_EQ(raw.colorSpace, "raw");
  EXPECT_EQ(raw.encoding, DisplayEncoding::Other);
}

TEST(ResolveDisplayView, StudioConfigDefaultsAreItsOwn) {
  const ColorConfig config = studioConfig();
  const DisplayView image = resolveDisplayView(config, {}, OutputKind::Image);
  EXPECT_EQ(image.display, "sRGB - Display");  // the config's default display
  EXPECT_EQ(image.view, "ACES 1.0 - SDR Video");
  const DisplayView video = resolveDisplayView(config, {}, OutputKind::Video);
  EXPECT_EQ(video.display, "Rec.1886 Rec.709 - Display");  // the first display naming 1886 or 709
  EXPECT_EQ(video.encoding, DisplayEncoding::Bt1886);
}

TEST(ResolveDisplayView, UnknownDisplayFromAFlagSuggestsTheNearest) {
  DisplayRequest request;
  request.display = flag("sRBG", "--display");
  try {
    resolveDisplayView(ColorConfig::builtin(), request, OutputKind::Image);
    FAIL() << "expected UsageError";
  } catch (const UsageError& e) {
    EXPECT_STREQ(e.what(),
                 "fracaleido: error: --display: unknown display 'sRBG' (did you mean 'sRGB'?); "
                 "the displays of the built-in config are sRGB, Rec.1886");
  }
}

TEST(ResolveDisplayView, UnknownViewFromTheTimelineIsAnInputErrorAtTheKey) {
  DisplayRequest request;
  request.view = key("Standart", "color_management.view", 7, 9);
  try {
    resolveDisplayView(ColorConfig::builtin(), request, OutputKind::Image);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(),
                 "shot.yaml:7:9: error: color_management.view: display 'sRGB' has no view 'Standart' (did you mean "
                 "'Standard'?); its views are Standard, ACES 1.0 - SDR Video, Raw");
  }
}

TEST(ResolveDisplayView, ViewIsCheckedAgainstTheChosenDisplay) {
  DisplayRequest request;
  request.display = flag("Rec.1886 Rec.709 - Display", "--display");
  request.view = flag("Standard", "--view");
  try {
    resolveDisplayView(studioConfig(), request, OutputKind::Image);
    FAIL() << "expected UsageError";
  } catch (const UsageError& e) {
    EXPECT_STREQ(e.what(),
                 "fracaleido: error: --view: display 'Rec.1886 Rec.709 - Display' has no view 'Standard'; "
                 "its views are ACES 1.0 - SDR Video, Un-tone-mapped");
  }
}

TEST(ResolveDisplayView, UnknownLookSuggestsTheNearest) {
  DisplayRequest request;
  request.look = flag("ACES 1.3 Reference Gamut Compresion", "--look");
  try {
    resolveDisplayView(ColorConfig::builtin(), request, OutputKind::Image);
    FAIL() << "expected UsageError";
  } catch (const UsageError& e) {
    EXPECT_STREQ(
        e.what(),
        "fracaleido: error: --look: unknown look 'ACES 1.3 Reference Gamut Compresion' (did you mean 'ACES 1.3 "
        "Reference Gamut Compression'?); the looks of the built-in config are ACES 1.3 Reference Gamut "
        "Compression");
  }
  request.look = flag("warm", "--look");
  EXPECT_THROW(resolveDisplayView(studioConfig(), request, OutputKind::Image), UsageError);  // a config with no looks
}

TEST(DisplayEncodingOf, RecognisesTheDisplaysByName) {
  EXPECT_EQ(displayEncodingOf("sRGB - Display"), DisplayEncoding::Srgb);
  EXPECT_EQ(displayEncodingOf("srgb_display"), DisplayEncoding::Srgb);
  EXPECT_EQ(displayEncodingOf("Rec.1886 Rec.709 - Display"), DisplayEncoding::Bt1886);
  EXPECT_EQ(displayEncodingOf("Display P3"), DisplayEncoding::Other);
  EXPECT_EQ(displayEncodingOf("raw"), DisplayEncoding::Other);
}

}  // namespace
}  // namespace fracaleido::color
