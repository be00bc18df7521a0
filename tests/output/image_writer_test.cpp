#include "output/image_writer.h"

#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <unistd.h>

#include <glm/vec2.hpp>

#include "core/aovs.h"
#include "core/color_math.h"
#include "core/errors.h"
#include "output/image_reader.h"
#include "scratch_dir.h"

namespace fracaleido::output {
namespace {

namespace fs = std::filesystem;
using OIIO::TypeDesc;
using testing::ScratchDir;

constexpr float kInf = std::numeric_limits<float>::infinity();
constexpr int kWidth = 7;
constexpr int kHeight = 5;

// A 7x5 frame with a known pattern: pixels where (x + y) % 3 == 0 miss (A = 0, Z = +inf,
// N = 0); the others hit with coverage 1, except every 4th pixel at 0.5 (edge antialiasing).
bool isMiss(int x, int y) { return (x + y) % 3 == 0; }
float coverageAt(int x, int y) {
  if (isMiss(x, y)) return 0.0f;
  return (x + kWidth * y) % 4 == 0 ? 0.5f : 1.0f;
}

FrameBuffers patternFrame() {
  FrameBuffers frame;
  frame.width = kWidth;
  frame.height = kHeight;
  for (int y = 0; y < kHeight; ++y) {
    for (int x = 0; x < kWidth; ++x) {
      const float a = coverageAt(x, y);
      // Unpremultiplied colour, some of it above 1 (scene-linear highlights).
      const float r = static_cast<float>(x) / 4.0f, g = static_cast<float>(y) / 3.0f, b = 0.25f;
      frame.rgba.insert(frame.rgba.end(), {r * a, g * a, b * a, a});
      const bool miss = isMiss(x, y);
      frame.aovs[aov::kDepth].push_back(miss ? kInf : 1.0f + static_cast<float>(x) + 0.125f * static_cast<float>(y));
      const float nx = static_cast<float>(x - 3), ny = static_cast<float>(y - 2), nz = 2.0f;
      const float len = std::sqrt(nx * nx + ny * ny + nz * nz);
      if (miss)
        frame.aovs[aov::kNormal].insert(frame.aovs[aov::kNormal].end(), {0.0f, 0.0f, 0.0f});
      else
        frame.aovs[aov::kNormal].insert(frame.aovs[aov::kNormal].end(), {nx / len, ny / len, nz / len});
      frame.aovs[aov::kSteps].push_back(static_cast<float>(miss ? 200 : 10 * x + y));
    }
  }
  return frame;
}

// output takes its display transform from the caller (the colour module's OCIO processor);
// these tests hand it the plain sRGB curve, which is what the built-in sRGB / Standard view is.
DisplayTransform srgbTransform() {
  DisplayTransform transform;
  transform.encode = [](std::span<float> rgb) {
    for (float& v : rgb) v = std::clamp(linearToSrgb(v), 0.0f, 1.0f);
  };
  transform.colorSpace = "sRGB - Display";
  transform.encoding = DisplayEncoding::Srgb;
  return transform;
}

ImageWriteSettings testSettings() {
  ImageWriteSettings settings;
  settings.backgroundLinear = {0.05f, 0.2f, 0.6f};
  settings.display = srgbTransform();
  settings.metadata.toolVersion = "9.8.7";
  settings.metadata.timelineHash = "0123456789abcdef";
  settings.metadata.timelinePath = "timelines/devils_hedron.yaml";
  settings.metadata.frame = 12;
  settings.metadata.timeSeconds = 0.5;
  return settings;
}

// What a display-referred pixel should hold: composite over the background, sRGB-encode.
float expectedDisplay(const FrameBuffers& frame, size_t pixel, int channel, glm::vec3 background) {
  const float a = frame.rgba[4 * pixel + 3];
  const float linear = frame.rgba[4 * pixel + size_t(channel)] + (1.0f - a) * background[channel];
  return std::clamp(linearToSrgb(linear), 0.0f, 1.0f);
}

struct ReadBack {
  OIIO::ImageSpec spec;
  std::vector<float> pixels;  // as float, whatever the file's format (uint8 -> 0..1)
};

ReadBack readImage(const fs::path& path) {
  auto in = OIIO::ImageInput::open(path.string());
  EXPECT_TRUE(in) << OIIO::geterror();
  if (!in) return {};
  ReadBack result{in->spec(), {}};
  result.pixels.resize(result.spec.image_pixels() * size_t(result.spec.nchannels));
  EXPECT_TRUE(in->read_image(0, 0, 0, result.spec.nchannels, TypeDesc::FLOAT, result.pixels.data())) << in->geterror();
  return result;
}

void writeText(const fs::path& file, const std::string& text) {
  std::ofstream out(file, std::ios::trunc);
  out << text;
}

// ---- Extensions ---------------------------------------------------------------------------

TEST(ImageFormatForPath, ByExtensionCaseInsensitive) {
  EXPECT_EQ(imageFormatForPath("a/f_0001.exr"), ImageFormat::Exr);
  EXPECT_EQ(imageFormatForPath("F.EXR"), ImageFormat::Exr);
  EXPECT_EQ(imageFormatForPath("still.png"), ImageFormat::Png);
  EXPECT_EQ(imageFormatForPath("still.Tif"), ImageFormat::Tiff);
  EXPECT_EQ(imageFormatForPath("still.tiff"), ImageFormat::Tiff);
  EXPECT_EQ(imageFormatForPath("still.jpg"), ImageFormat::Jpeg);
  EXPECT_EQ(imageFormatForPath("still.JPEG"), ImageFormat::Jpeg);
  EXPECT_EQ(imageFormatForPath("still.bmp"), std::nullopt);
  EXPECT_EQ(imageFormatForPath("film.mp4"), std::nullopt);
  EXPECT_EQ(imageFormatForPath("noextension"), std::nullopt);
  EXPECT_EQ(imageFormatForPath("exr"), std::nullopt);
}

// One row per format (image_format.cpp): every format has one, each extension leads to its row,
// and the list every message gives is made from the rows' first extensions.
TEST(ImageFormatTable, EveryFormatHasARowAndTheMessageListsTheirExtensions) {
  std::vector<ImageFormat> formats;
  for (const ImageFormatInfo& info : imageFormats()) {
    formats.push_back(info.format);
    EXPECT_EQ(&imageFormatInfo(info.format), &info);
    for (std::string_view extension : info.extensions) {
      if (!extension.empty()) {
        EXPECT_EQ(imageFormatForPath("a" + std::string(extension)), info.format) << extension;
      }
    }
    EXPECT_EQ(writesAovs(info.format), info.sceneLinear);
    EXPECT_EQ(displayBitsOf(info.format, 0), info.bits[0]) << info.name;
  }
  EXPECT_EQ(formats,
            (std::vector<ImageFormat>{ImageFormat::Exr, ImageFormat::Png, ImageFormat::Tiff, ImageFormat::Jpeg}));
  EXPECT_EQ(supportedImageExtensions(), ".exr, .png, .tif or .jpg");
  EXPECT_EQ(displayBitsOf(ImageFormat::Png, 16), 16);
}

TEST(ImageFormatTable, ThePathsWithoutAFormatAreUsageErrorsNamingWhatIsMissing) {
  const auto message = [](const fs::path& path) {
    try {
      imageFormatOrUsageError(path);
    } catch (const UsageError& e) {
      EXPECT_EQ(e.flag(), "-o");
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(message("out/still.BMP"),
            "fracaleido: error: -o: unsupported output extension '.BMP' (expected .exr, .png, .tif or .jpg)");
  EXPECT_EQ(message("out/f_####"),
            "fracaleido: error: -o: output file 'out/f_####' has no extension (expected .exr, .png, .tif or .jpg)");
  EXPECT_EQ(message("out/still.Tiff"), "no error");
}

// The reader names the same extensions (`encode` of a sequence that is not one of them).
TEST(ReadImageInfo, AnUnsupportedExtensionIsAnInputErrorListingTheFormats) {
  try {
    readImageInfo("frames/f_0000.gif");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(),
                 "frames/f_0000.gif: error: cannot read image: unsupported extension '.gif' (expected .exr, .png, .tif "
                 "or .jpg)");
  }
}

TEST(WriteImage, UnsupportedExtensionIsAUsageErrorAndWritesNothing) {
  ScratchDir dir;
  try {
    writeImage(dir / "still.bmp", patternFrame(), testSettings());
    FAIL() << "expected UsageError";
  } catch (const UsageError& error) {
    EXPECT_EQ(error.flag(), "-o");
    EXPECT_STREQ(error.what(),
                 "fracaleido: error: -o: unsupported output extension '.bmp' (expected .exr, .png, .tif or .jpg)");
  }
  EXPECT_TRUE(dir.names().empty());
  try {
    writeImage(dir / "still", patternFrame(), testSettings());
    FAIL() << "expected UsageError";
  } catch (const UsageError& error) {
    EXPECT_EQ(std::string(error.what()), "fracaleido: error: -o: output file '" + (dir / "still").string() +
                                             "' has no extension (expected .exr, .png, .tif or .jpg)");
  }
  EXPECT_TRUE(dir.names().empty());
}

TEST(WriteImage, MismatchedBuffersAreAnInternalError) {
  ScratchDir dir;
  FrameBuffers frame = patternFrame();
  frame.aovs[aov::kDepth].pop_back();
  EXPECT_THROW(writeImage(dir / "f.exr", frame, testSettings()), InternalError);
  EXPECT_TRUE(dir.names().empty());
}

// Jobs render display images without AOVs: only EXR needs them, the others take rgba alone.
TEST(WriteImage, OnlyExrWritesTheAovPlanes) {
  EXPECT_TRUE(writesAovs(ImageFormat::Exr));
  for (ImageFormat format : {ImageFormat::Png, ImageFormat::Tiff, ImageFormat::Jpeg}) EXPECT_FALSE(writesAovs(format));
  ScratchDir dir;
  const FrameBuffers full = patternFrame();
  FrameBuffers colourOnly;
  colourOnly.width = full.width;
  colourOnly.height = full.height;
  colourOnly.rgba = full.rgba;
  writeImage(dir / "full.png", full, testSettings());
  writeImage(dir / "colour.png", colourOnly, testSettings());
  EXPECT_EQ(readImage(dir / "full.png").pixels, readImage(dir / "colour.png").pixels);
  EXPECT_THROW(writeImage(dir / "colour.exr", colourOnly, testSettings()), InternalError);
}

// ---- EXR ------------------------------------------------------------------------------

class ExrTest : public ::testing::Test {
 protected:
  void SetUp() override {
    writeImage(path_, frame_, testSettings());
    image_ = readImage(path_);
  }
  float at(size_t pixel, int channel) const { return image_.pixels[pixel * 9 + size_t(channel)]; }

  ScratchDir dir_;
  fs::path path_ = dir_ / "f_0012.exr";
  FrameBuffers frame_ = patternFrame();
  ReadBack image_;
};

TEST_F(ExrTest, ChannelsNamesFormatsAndOrder) {
  const OIIO::ImageSpec& spec = image_.spec;
  EXPECT_EQ(spec.width, kWidth);
  EXPECT_EQ(spec.height, kHeight);
  ASSERT_EQ(spec.nchannels, 9);
  const std::vector<std::string> names(spec.channelnames.begin(), spec.channelnames.end());
  // The order OIIO reads an EXR back in (OpenEXR itself stores channels sorted by name).
  EXPECT_EQ(names, (std::vector<std::string>{"R", "G", "B", "A", "Z", "steps", "N.X", "N.Y", "N.Z"}));
  const TypeDesc h = TypeDesc::HALF, f = TypeDesc::FLOAT;
  const TypeDesc expected[9] = {h, h, h, h, f, f, h, h, h};
  for (int c = 0; c < 9; ++c) EXPECT_EQ(spec.channelformat(c), expected[c]) << names[size_t(c)];
  EXPECT_EQ(spec.alpha_channel, 3);
  EXPECT_EQ(spec.z_channel, 4);
  EXPECT_EQ(spec.get_string_attribute("compression"), "zip");
}

TEST_F(ExrTest, ValuesRoundTripWithinHalfPrecision) {
  for (size_t i = 0; i < frame_.pixelCount(); ++i) {
    const auto halfTolerance = [](float v) { return std::max(1e-3f * std::abs(v), 1e-6f); };
    for (int c = 0; c < 4; ++c) {
      const float v = frame_.rgba[4 * i + size_t(c)];
      EXPECT_NEAR(at(i, c), v, halfTolerance(v)) << "pixel " << i << " channel " << c;
    }
    for (int c = 0; c < 3; ++c) {
      const float v = frame_.aovs[aov::kNormal][3 * i + size_t(c)];
      EXPECT_NEAR(at(i, 6 + c), v, halfTolerance(v)) << "pixel " << i << " normal " << c;
    }
    EXPECT_EQ(at(i, 5), frame_.aovs[aov::kSteps][i]) << "steps are float: exact";
  }
}

// writeImage hands OIIO an EXR 64 rows at a time: 150 rows are three writes, the last partial.
TEST(WriteExr, ATallFrameIsWrittenInBandsWithEveryRowInPlace) {
  FrameBuffers frame;
  frame.width = 3;
  frame.height = 150;
  const size_t pixels = frame.pixelCount();
  frame.rgba.assign(4 * pixels, 0.5f);
  frame.aovs[aov::kNormal].assign(3 * pixels, 0.0f);
  for (size_t i = 0; i < pixels; ++i) {
    frame.aovs[aov::kDepth].push_back(static_cast<float>(i) + 0.25f);  // float channels: exact
    frame.aovs[aov::kSteps].push_back(static_cast<float>(pixels - i));
  }
  ScratchDir dir;
  writeImage(dir / "tall.exr", frame, testSettings());
  const ReadBack image = readImage(dir / "tall.exr");
  ASSERT_EQ(image.spec.height, 150);
  ASSERT_EQ(image.spec.nchannels, 9);  // R G B A Z steps N.X N.Y N.Z
  for (size_t i = 0; i < pixels; ++i) {
    ASSERT_EQ(image.pixels[9 * i + 4], frame.aovs[aov::kDepth][i]) << "pixel " << i;
    ASSERT_EQ(image.pixels[9 * i + 5], frame.aovs[aov::kSteps][i]) << "pixel " << i;
  }
}

TEST_F(ExrTest, DepthIsExactFloatAndInfiniteOnMisses) {
  for (int y = 0; y < kHeight; ++y) {
    for (int x = 0; x < kWidth; ++x) {
      const size_t i = size_t(y * kWidth + x);
      if (isMiss(x, y)) {
        EXPECT_EQ(at(i, 4), kInf) << x << "," << y;
        EXPECT_EQ(at(i, 3), 0.0f) << "alpha 0 on a miss";
        EXPECT_EQ(at(i, 0), 0.0f) << "the background is not in the EXR";
      } else {
        EXPECT_EQ(at(i, 4), frame_.aovs[aov::kDepth][i]) << x << "," << y;
      }
    }
  }
}

TEST_F(ExrTest, Metadata) {
  const OIIO::ImageSpec& spec = image_.spec;
  EXPECT_EQ(spec.get_string_attribute("fracaleido:colorSpace"), "lin_rec709");
  EXPECT_EQ(spec.get_string_attribute("fracaleido:version"), "9.8.7");
  EXPECT_EQ(spec.get_string_attribute("fracaleido:timelineHash"), "0123456789abcdef");
  EXPECT_EQ(spec.get_string_attribute("fracaleido:timeline"), "timelines/devils_hedron.yaml");
  EXPECT_EQ(spec.get_int_attribute("fracaleido:frame", -1), 12);
  EXPECT_DOUBLE_EQ(spec.get_float_attribute("fracaleido:timeSeconds", -1.0f), 0.5);
  EXPECT_EQ(spec.get_string_attribute("Software"), "Fracaleido 9.8.7");

  const OIIO::ParamValue* chroma = spec.find_attribute("chromaticities");
  ASSERT_NE(chroma, nullptr);
  ASSERT_EQ(chroma->type(), TypeDesc(TypeDesc::FLOAT, 8));
  const float* values = static_cast<const float*>(chroma->data());
  const float rec709[8] = {0.64f, 0.33f, 0.30f, 0.60f, 0.15f, 0.06f, 0.3127f, 0.3290f};
  for (int k = 0; k < 8; ++k) EXPECT_FLOAT_EQ(values[k], rec709[k]) << k;
}

TEST(WriteExr, NamesAStudioWorkingSpaceAndLeavesOutUnknownChromaticities) {
  ScratchDir dir;
  ImageWriteSettings settings = testSettings();
  settings.sceneColorSpace = {"ACEScg",
                              std::array<float, 8>{0.713f, 0.293f, 0.165f, 0.830f, 0.128f, 0.044f, 0.32168f, 0.33767f}};
  writeImage(dir / "acescg.exr", patternFrame(), settings);
  const ReadBack acescg = readImage(dir / "acescg.exr");
  EXPECT_EQ(acescg.spec.get_string_attribute("fracaleido:colorSpace"), "ACEScg");
  const OIIO::ParamValue* chroma = acescg.spec.find_attribute("chromaticities");
  ASSERT_NE(chroma, nullptr);
  EXPECT_FLOAT_EQ(static_cast<const float*>(chroma->data())[6], 0.32168f);  // the ACES white

  settings.sceneColorSpace = {"scene_linear_unknown", std::nullopt};
  writeImage(dir / "unknown.exr", patternFrame(), settings);
  EXPECT_EQ(readImage(dir / "unknown.exr").spec.find_attribute("chromaticities"), nullptr);
}

TEST_F(ExrTest, NoTemporaryFilesAreLeft) { EXPECT_EQ(dir_.names(), std::vector<std::string>{"f_0012.exr"}); }

TEST_F(ExrTest, ReplacesAnExistingFile) {
  FrameBuffers other = patternFrame();
  for (float& v : other.aovs[aov::kSteps]) v = 7.0f;
  writeImage(path_, other, testSettings());
  const ReadBack replaced = readImage(path_);
  ASSERT_EQ(replaced.pixels.size(), image_.pixels.size());
  EXPECT_EQ(replaced.pixels[5], 7.0f);
  EXPECT_EQ(dir_.names(), std::vector<std::string>{"f_0012.exr"});
}

// The AOVs of docs/shading.md: AO, P.X/Y/Z, albedo.R/G/B and trap.X/Y/Z, written when the frame has them.
TEST(WriteExr, AovChannelsWhenTheFrameHasThem) {
  ScratchDir dir;
  FrameBuffers frame = patternFrame();
  std::vector<float>& ao = frame.aovs[aov::kAo];
  std::vector<float>& albedo = frame.aovs[aov::kAlbedo];
  std::vector<float>& trap = frame.aovs[aov::kTrap];
  std::vector<float>& position = frame.aovs[aov::kPosition];
  for (size_t i = 0; i < frame.pixelCount(); ++i) {
    const float v = static_cast<float>(i);
    ao.push_back(1.0f - v / 64.0f);
    albedo.insert(albedo.end(), {v / 40.0f, 0.5f, 0.25f});
    trap.insert(trap.end(), {1000.0f + v / 7.0f, 1e-4f * v, 0.0f});                   // float: large and small exact
    position.insert(position.end(), {-2.0f + v / 3.0f, 1234.5678f + v, -1e-5f * v});  // float too
  }
  writeImage(dir / "aov.exr", frame, testSettings());
  const ReadBack image = readImage(dir / "aov.exr");
  const std::vector<std::string> names(image.spec.channelnames.begin(), image.spec.channelnames.end());
  ASSERT_EQ(names, (std::vector<std::string>{"R", "G", "B", "A", "Z", "AO", "steps", "N.X", "N.Y", "N.Z", "P.X", "P.Y",
                                             "P.Z", "albedo.R", "albedo.G", "albedo.B", "trap.X", "trap.Y", "trap.Z"}));
  const TypeDesc h = TypeDesc::HALF, f = TypeDesc::FLOAT;
  constexpr int kChannels = 19;
  const TypeDesc formats[kChannels] = {h, h, h, h, f, h, f, h, h, h, f, f, f, h, h, h, f, f, f};
  for (int c = 0; c < kChannels; ++c) EXPECT_EQ(image.spec.channelformat(c), formats[c]) << names[size_t(c)];
  EXPECT_EQ(image.spec.alpha_channel, 3);
  EXPECT_EQ(image.spec.z_channel, 4);
  for (size_t i = 0; i < frame.pixelCount(); ++i) {
    const float* px = &image.pixels[kChannels * i];
    EXPECT_NEAR(px[5], ao[i], 1e-3f) << "AO, pixel " << i;
    EXPECT_EQ(px[6], frame.aovs[aov::kSteps][i]);
    for (size_t c = 0; c < 3; ++c) {
      EXPECT_EQ(px[10 + c], position[3 * i + c]) << "P, pixel " << i;
      EXPECT_NEAR(px[13 + c], albedo[3 * i + c], 1e-3f) << "albedo, pixel " << i;
      EXPECT_EQ(px[16 + c], trap[3 * i + c]) << "trap, pixel " << i;
    }
  }
}

// Whatever the table holds: a frame with every AOV plane is written as R G B A and then the
// table's channels, row by row, each of the row's type, holding its plane's values; no channel
// comes from anywhere else, and no name twice. The channel count the writer names is the
// table's.
TEST(WriteExr, EveryChannelBeyondTheColourComesFromTheAovTable) {
  ScratchDir dir;
  FrameBuffers frame = patternFrame();
  for (size_t row = 0; row < kAovs.size(); ++row) {
    const size_t n = size_t(kAovs[row].components());
    frame.aovs[row].resize(n * frame.pixelCount());
    for (size_t k = 0; k < frame.aovs[row].size(); ++k)  // distinct, and exact in half: k / 8 + row
      frame.aovs[row][k] = static_cast<float>(k % 64) / 8.0f + static_cast<float>(row);
  }
  writeImage(dir / "table.exr", frame, testSettings());
  const ReadBack image = readImage(dir / "table.exr");
  std::vector<std::string> expected = {"R", "G", "B", "A"};
  std::vector<std::pair<size_t, size_t>> source = {{0, 0}, {0, 1}, {0, 2}, {0, 3}};  // (row + 1, component); 0: rgba
  for (size_t row = 0; row < kAovs.size(); ++row)
    for (size_t c = 0; c < size_t(kAovs[row].components()); ++c) {
      expected.emplace_back(kAovs[row].channels[c]);
      source.emplace_back(row + 1, c);
    }
  const std::vector<std::string> names(image.spec.channelnames.begin(), image.spec.channelnames.end());
  ASSERT_EQ(names, expected);
  std::vector<std::string> sorted = names;
  std::sort(sorted.begin(), sorted.end());
  EXPECT_EQ(std::adjacent_find(sorted.begin(), sorted.end()), sorted.end()) << "a channel name twice";
  const auto channels = static_cast<size_t>(image.spec.nchannels);
  for (size_t k = 4; k < channels; ++k) {
    const Aov& row = kAovs[source[k].first - 1];
    EXPECT_EQ(image.spec.channelformat(int(k)), row.precision == AovPrecision::Half ? TypeDesc::HALF : TypeDesc::FLOAT)
        << names[k];
    const std::vector<float>& plane = frame.aovs[source[k].first - 1];
    const size_t n = size_t(row.components());
    for (size_t i = 0; i < frame.pixelCount(); ++i)
      ASSERT_EQ(image.pixels[channels * i + k], plane[n * i + source[k].second]) << names[k] << ", pixel " << i;
  }
}

TEST(WriteExr, AovPlanesOfTheWrongSizeAreAnInternalError) {
  for (const size_t row : {aov::kAlbedo, aov::kPosition, aov::kNormal}) {
    ScratchDir dir;
    FrameBuffers frame = patternFrame();
    frame.aovs[row].assign(size_t(kAovs[row].components()) * frame.pixelCount() - 1, 0.0f);
    EXPECT_THROW(writeImage(dir / "f.exr", frame, testSettings()), InternalError) << kAovs[row].name;
    EXPECT_TRUE(dir.names().empty());
  }
}

// Z is the EXR's z channel (ImageSpec::z_channel 4): a frame without depth is a caller's bug;
// the other planes are optional.
TEST(WriteExr, OnlyTheDepthPlaneIsRequired) {
  ScratchDir dir;
  FrameBuffers frame = patternFrame();
  frame.aovs[aov::kDepth].clear();
  EXPECT_THROW(writeImage(dir / "f.exr", frame, testSettings()), InternalError);
  FrameBuffers depthOnly = patternFrame();
  for (size_t row = 0; row < kAovs.size(); ++row)
    if (row != aov::kDepth) depthOnly.aovs[row].clear();
  writeImage(dir / "z.exr", depthOnly, testSettings());
  const ReadBack image = readImage(dir / "z.exr");
  EXPECT_EQ(image.spec.channelnames, (std::vector<std::string>{"R", "G", "B", "A", "Z"}));
  EXPECT_EQ(image.spec.z_channel, 4);
}

// ---- PNG / TIFF / JPEG -----------------------------------------------------------------------

TEST(WritePng, CompositeOverBackgroundSrgbEncodedToOneCodeValue) {
  ScratchDir dir;
  const FrameBuffers frame = patternFrame();
  const ImageWriteSettings settings = testSettings();
  writeImage(dir / "still.png", frame, settings);

  const ReadBack image = readImage(dir / "still.png");
  ASSERT_EQ(image.spec.nchannels, 3);
  EXPECT_EQ(image.spec.format, TypeDesc::UINT8);
  EXPECT_EQ(image.spec.alpha_channel, -1);
  for (size_t i = 0; i < frame.pixelCount(); ++i) {
    for (int c = 0; c < 3; ++c) {
      const float expected = expectedDisplay(frame, i, c, settings.backgroundLinear) * 255.0f;
      EXPECT_NEAR(image.pixels[3 * i + size_t(c)] * 255.0f, expected, 1.0f) << "pixel " << i << " channel " << c;
    }
  }
  EXPECT_EQ(dir.names(), std::vector<std::string>{"still.png"});
}

TEST(WritePng, ExactCodesAreNotDithered) {
  // A miss over a background that encodes to exact codes (0 and 1) must stay exact.
  ScratchDir dir;
  FrameBuffers frame = patternFrame();
  for (float& v : frame.rgba) v = 0.0f;
  ImageWriteSettings settings = testSettings();
  settings.backgroundLinear = {0.0f, 1.0f, 0.0f};
  writeImage(dir / "flat.png", frame, settings);
  const ReadBack image = readImage(dir / "flat.png");
  for (size_t i = 0; i < frame.pixelCount(); ++i) {
    EXPECT_EQ(image.pixels[3 * i + 0], 0.0f);
    EXPECT_EQ(image.pixels[3 * i + 1], 1.0f);
    EXPECT_EQ(image.pixels[3 * i + 2], 0.0f);
  }
}

TEST(WritePng, DitherAveragesToTheExactValue) {
  // A flat mid-grey that falls between two codes: the 4x4 dither's mean over a full tile is
  // the exact value to within 1/32 of a code.
  ScratchDir dir;
  FrameBuffers frame;
  frame.width = 8;
  frame.height = 8;
  frame.rgba.assign(4 * 64, 0.0f);
  ImageWriteSettings settings = testSettings();
  settings.backgroundLinear = glm::vec3(0.2f);
  writeImage(dir / "grey.png", frame, settings);
  const ReadBack image = readImage(dir / "grey.png");
  double sum = 0;
  for (size_t i = 0; i < 64; ++i) sum += image.pixels[3 * i] * 255.0;
  EXPECT_NEAR(sum / 64.0, linearToSrgb(0.2f) * 255.0, 1.0 / 32.0);
}

// quantiseDisplayFrame against the rule written out per value, on a frame large enough to be
// split across two threads (and one too small to be), 8 bits dithered and 16 rounded.
TEST(QuantiseDisplayFrame, EveryCodeIsTheDitheredOrRoundedValue) {
  static constexpr int kBayer[4][4] = {{0, 8, 2, 10}, {12, 4, 14, 6}, {3, 11, 1, 9}, {15, 7, 13, 5}};
  for (const glm::ivec2 size : {glm::ivec2(700, 400), glm::ivec2(13, 7)}) {
    DisplayFrame frame{size.x, size.y, {}};
    for (size_t i = 0; i < frame.pixelCount() * 3; ++i)
      frame.rgb.push_back(static_cast<float>((i * 7919) % 1201) / 1100.0f - 0.05f);  // -0.05..1.04
    const DisplayCodes bytes = quantiseDisplayFrame(frame, 8), words = quantiseDisplayFrame(frame, 16);
    ASSERT_EQ(bytes.bytes.size(), frame.rgb.size());
    ASSERT_EQ(words.words.size(), frame.rgb.size());
    EXPECT_TRUE(bytes.words.empty());
    EXPECT_TRUE(words.bytes.empty());
    size_t wrong = 0;
    for (size_t i = 0; i < frame.rgb.size(); ++i) {
      const size_t pixel = i / 3, x = pixel % size_t(size.x), y = pixel / size_t(size.x);
      const float threshold = (static_cast<float>(kBayer[y % 4][x % 4]) + 0.5f) / 16.0f;
      const auto dithered = static_cast<int>(std::floor(std::clamp(frame.rgb[i] * 255.0f + threshold, 0.0f, 255.0f)));
      const auto rounded = static_cast<int>(std::floor(std::clamp(frame.rgb[i] * 65535.0f + 0.5f, 0.0f, 65535.0f)));
      if (bytes.bytes[i] != dithered || words.words[i] != rounded) ++wrong;
    }
    EXPECT_EQ(wrong, 0u) << size.x << "x" << size.y;
  }
  EXPECT_THROW(quantiseDisplayFrame(DisplayFrame{2, 2, std::vector<float>(11)}, 8), InternalError);
  EXPECT_THROW(quantiseDisplayFrame(DisplayFrame{2, 2, std::vector<float>(12)}, 12), InternalError);
}

TEST(WritePng, MetadataAsText) {
  ScratchDir dir;
  writeImage(dir / "still.png", patternFrame(), testSettings());
  const ReadBack image = readImage(dir / "still.png");
  EXPECT_EQ(image.spec.get_string_attribute("fracaleido:timelineHash"), "0123456789abcdef");
  EXPECT_EQ(image.spec.get_string_attribute("fracaleido:timeline"), "timelines/devils_hedron.yaml");
  EXPECT_EQ(image.spec.get_string_attribute("fracaleido:version"), "9.8.7");
  EXPECT_EQ(image.spec.get_string_attribute("fracaleido:frame"), "12");
  EXPECT_EQ(image.spec.get_string_attribute("fracaleido:timeSeconds"), "0.5");
  EXPECT_EQ(image.spec.get_string_attribute("fracaleido:colorSpace"), "sRGB - Display");
  EXPECT_EQ(image.spec.get_string_attribute("Software"), "Fracaleido 9.8.7");
  EXPECT_EQ(image.spec.get_string_attribute("oiio:ColorSpace"), "sRGB");
}

TEST(WritePng, Bt1886DisplayIsTaggedGamma24) {
  ScratchDir dir;
  ImageWriteSettings settings = testSettings();
  settings.display.colorSpace = "Rec.1886 Rec.709 - Display";
  settings.display.encoding = DisplayEncoding::Bt1886;
  writeImage(dir / "video_look.png", patternFrame(), settings);
  const ReadBack image = readImage(dir / "video_look.png");
  EXPECT_EQ(image.spec.get_string_attribute("oiio:ColorSpace"), "Gamma2.4");  // a gAMA chunk of 1/2.4
  EXPECT_EQ(image.spec.get_string_attribute("fracaleido:colorSpace"), "Rec.1886 Rec.709 - Display");
}

TEST(WritePng, SixteenBitWhenAskedRoundedToNearest) {
  ScratchDir dir;
  const FrameBuffers frame = patternFrame();
  ImageWriteSettings settings = testSettings();
  settings.displayBits = 16;
  writeImage(dir / "deep.png", frame, settings);
  const ReadBack image = readImage(dir / "deep.png");
  EXPECT_EQ(image.spec.format, TypeDesc::UINT16);
  for (size_t i = 0; i < frame.pixelCount(); ++i)
    for (int c = 0; c < 3; ++c)
      EXPECT_NEAR(image.pixels[3 * i + size_t(c)] * 65535.0f,
                  expectedDisplay(frame, i, c, settings.backgroundLinear) * 65535.0f, 0.5f);
}

TEST(WriteImage, TheDisplayTransformSeesTheCompositeInSceneLinear) {
  ScratchDir dir;
  FrameBuffers frame;
  frame.width = 2;
  frame.height = 1;
  frame.rgba = {0.5f, 0.25f, 0.0f, 0.5f, 0.0f, 0.0f, 0.0f, 0.0f};  // half-covered, then a miss
  ImageWriteSettings settings = testSettings();
  settings.backgroundLinear = {0.0f, 0.5f, 1.0f};
  std::vector<float> seen;
  settings.display.encode = [&seen](std::span<float> rgb) {
    seen.assign(rgb.begin(), rgb.end());
    for (float& v : rgb) v = 0.5f;
  };
  writeImage(dir / "f.tif", frame, settings);
  EXPECT_EQ(seen, (std::vector<float>{0.5f, 0.5f, 0.5f, 0.0f, 0.5f, 1.0f}));
  const ReadBack image = readImage(dir / "f.tif");
  EXPECT_NEAR(image.pixels[0], 0.5f, 1.0f / 65535.0f);  // what the transform returned is what is written
}

TEST(WriteImage, DisplayFormatsWithoutATransformAreAnInternalError) {
  ScratchDir dir;
  ImageWriteSettings settings = testSettings();
  settings.display = {};
  EXPECT_THROW(writeImage(dir / "f.png", patternFrame(), settings), InternalError);
  EXPECT_TRUE(dir.names().empty());
  writeImage(dir / "f.exr", patternFrame(), settings);  // EXR needs none
}

TEST(WriteImage, BitDepthsTheFormatCannotHoldAreUsageErrors) {
  ScratchDir dir;
  ImageWriteSettings settings = testSettings();
  const auto message = [&](const char* name, int bits) {
    settings.displayBits = bits;
    try {
      writeImage(dir / name, patternFrame(), settings);
    } catch (const UsageError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(message("f.jpg", 16), "fracaleido: error: --bit-depth: JPEG holds 8 bits only");
  EXPECT_EQ(message("f.exr", 16),
            "fracaleido: error: --bit-depth: is for PNG and TIFF; EXR keeps half and float channels");
  EXPECT_EQ(message("f.png", 12), "fracaleido: error: --bit-depth: expected 8 or 16, got 12");
  EXPECT_TRUE(dir.names().empty());
  EXPECT_EQ(message("f.tif", 8), "no error");
}

TEST(WriteTiff, SixteenBitRgbRoundedToNearest) {
  ScratchDir dir;
  const FrameBuffers frame = patternFrame();
  const ImageWriteSettings settings = testSettings();
  writeImage(dir / "still.tif", frame, settings);

  const ReadBack image = readImage(dir / "still.tif");
  ASSERT_EQ(image.spec.nchannels, 3);
  EXPECT_EQ(image.spec.format, TypeDesc::UINT16);
  for (size_t i = 0; i < frame.pixelCount(); ++i) {
    for (int c = 0; c < 3; ++c) {
      const float expected = expectedDisplay(frame, i, c, settings.backgroundLinear) * 65535.0f;
      EXPECT_NEAR(image.pixels[3 * i + size_t(c)] * 65535.0f, expected, 1.0f) << "pixel " << i << " channel " << c;
    }
  }
  EXPECT_EQ(image.spec.get_string_attribute("Software"), "Fracaleido 9.8.7");
  const std::string description = image.spec.get_string_attribute("ImageDescription");
  EXPECT_NE(description.find("0123456789abcdef"), std::string::npos) << description;
  EXPECT_NE(description.find("frame 12"), std::string::npos) << description;
  EXPECT_EQ(dir.names(), std::vector<std::string>{"still.tif"});
}

TEST(WriteJpeg, EightBitRgbCloseToTheComposite) {
  // JPEG is lossy: a smooth frame (one colour, full coverage) keeps its value closely.
  ScratchDir dir;
  FrameBuffers frame;
  frame.width = 16;
  frame.height = 16;
  for (int i = 0; i < 256; ++i) frame.rgba.insert(frame.rgba.end(), {0.4f, 0.1f, 0.02f, 1.0f});
  const ImageWriteSettings settings = testSettings();
  writeImage(dir / "still.jpg", frame, settings);

  const ReadBack image = readImage(dir / "still.jpg");
  ASSERT_EQ(image.spec.nchannels, 3);
  EXPECT_EQ(image.spec.format, TypeDesc::UINT8);
  for (size_t i = 0; i < frame.pixelCount(); ++i) {
    for (int c = 0; c < 3; ++c) {
      const float expected = expectedDisplay(frame, i, c, settings.backgroundLinear) * 255.0f;
      EXPECT_NEAR(image.pixels[3 * i + size_t(c)] * 255.0f, expected, 3.0f) << "pixel " << i << " channel " << c;
    }
  }
  EXPECT_NE(image.spec.get_string_attribute("ImageDescription").find("0123456789abcdef"), std::string::npos);
  EXPECT_EQ(dir.names(), std::vector<std::string>{"still.jpg"});
}

TEST(WriteImage, ReplacesAnExistingNonImageFile) {
  ScratchDir dir;
  writeText(dir / "still.png", "an old file that is not a PNG");
  writeImage(dir / "still.png", patternFrame(), testSettings());
  const ReadBack image = readImage(dir / "still.png");
  EXPECT_EQ(image.spec.width, kWidth);
  EXPECT_EQ(dir.names(), std::vector<std::string>{"still.png"});
}

// ---- Failures leave nothing behind ---------------------------------------------------------

TEST(WriteImage, MissingFolderIsAFailureAndLeavesNothing) {
  ScratchDir dir;
  for (const char* name : {"f.exr", "f.png", "f.tif", "f.jpg"}) {
    try {
      writeImage(dir / "missing" / name, patternFrame(), testSettings());
      FAIL() << "expected Failure for " << name;
    } catch (const Failure& error) {
      EXPECT_NE(std::string(error.what()).find((dir / "missing" / name).string()), std::string::npos) << error.what();
    }
  }
  EXPECT_TRUE(dir.names().empty());
}

TEST(WriteImage, FolderThatIsAFileIsAFailureAndLeavesNothing) {
  ScratchDir dir;
  writeText(dir / "plain", "x");
  EXPECT_THROW(writeImage(dir / "plain" / "f.exr", patternFrame(), testSettings()), Failure);
  EXPECT_EQ(dir.names(), std::vector<std::string>{"plain"});
}

TEST(WriteImage, ReadOnlyFolderIsAFailureAndLeavesNothing) {
  ScratchDir dir;
  const fs::path readOnly = dir / "read-only";
  fs::create_directories(readOnly);
  fs::permissions(readOnly, fs::perms::owner_read | fs::perms::owner_exec);
  const bool stillWritable = ::access(readOnly.c_str(), W_OK) == 0;  // e.g. running as root
  if (!stillWritable) {
    EXPECT_THROW(writeImage(readOnly / "f.png", patternFrame(), testSettings()), Failure);
    EXPECT_TRUE(fs::is_empty(readOnly));
  }
  fs::permissions(readOnly, fs::perms::owner_all);
  if (stillWritable) GTEST_SKIP() << "permissions do not restrict this user (root?)";
}

}  // namespace
}  // namespace fracaleido::output
