#include "output/image_writer.h"

#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cctype>
#include <cstdint>
#include <limits>
#include <vector>

#include "core/color_math.h"
#include "core/errors.h"
#include "core/version.h"
#include "output/atomic_file.h"

namespace fracaleido::output {
namespace {

namespace fs = std::filesystem;
using OIIO::ImageSpec;
using OIIO::TypeDesc;

// ---- Formats ---------------------------------------------------------------------------

std::string lowercase(std::string text) {
  std::transform(text.begin(), text.end(), text.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return text;
}

// OIIO's plugin names (ImageOutput::create accepts them in place of a file name).
const char* oiioFormatName(ImageFormat format) {
  switch (format) {
    case ImageFormat::Exr: return "openexr";
    case ImageFormat::Png: return "png";
    case ImageFormat::Tiff: return "tiff";
    case ImageFormat::Jpeg: return "jpeg";
  }
  return "";
}

ImageFormat formatOrUsageError(const fs::path& path) {
  if (auto format = imageFormatForPath(path)) return *format;
  const std::string expected = " (expected .exr, .png, .tif or .jpg)";
  const std::string extension = path.extension().string();
  if (extension.empty()) throw UsageError("-o", "output file '" + path.string() + "' has no extension" + expected);
  throw UsageError("-o", "unsupported output extension '" + extension + "'" + expected);
}

// A caller bug, not a user error: the renderer hands over planes of the wrong size.
void checkBufferSizes(const FrameBuffers& frame, ImageFormat format) {
  const size_t pixels = frame.pixelCount();
  bool ok = frame.width > 0 && frame.height > 0 && frame.rgba.size() == 4 * pixels;
  if (format == ImageFormat::Exr)
    ok = ok && frame.depth.size() == pixels && frame.normal.size() == 3 * pixels && frame.steps.size() == pixels;
  if (!ok)
    throw InternalError("internal error: writeImage: buffer sizes do not match " + std::to_string(frame.width) +
                        "x" + std::to_string(frame.height));
}

// ---- Metadata --------------------------------------------------------------------------

std::string toolVersion(const ImageMetadata& metadata) {
  return metadata.toolVersion.empty() ? std::string(kVersion) : metadata.toolVersion;
}

// Shortest text that reads back as the same double ("0.5", not "0.500000").
std::string shortestText(double value) {
  std::array<char, 32> buffer{};
  auto [end, ec] = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value);
  return ec == std::errc() ? std::string(buffer.data(), end) : std::to_string(value);
}

// One human-readable line for formats that only keep standard tags (TIFF, JPEG).
std::string description(const ImageMetadata& metadata) {
  return "Fracaleido " + toolVersion(metadata) + "; timeline " + metadata.timelinePath + " (hash " +
         metadata.timelineHash + "); frame " + std::to_string(metadata.frame) + "; time " +
         shortestText(metadata.timeSeconds) + " s";
}

// EXR keeps typed attributes of any name.
void addTypedMetadata(ImageSpec& spec, const ImageMetadata& metadata) {
  spec.attribute("Software", "Fracaleido " + toolVersion(metadata));
  spec.attribute("fracaleido:version", toolVersion(metadata));
  spec.attribute("fracaleido:timelineHash", metadata.timelineHash);
  spec.attribute("fracaleido:timeline", metadata.timelinePath);
  spec.attribute("fracaleido:frame", metadata.frame);
  spec.attribute("fracaleido:timeSeconds", TypeDesc::DOUBLE, &metadata.timeSeconds);
}

// PNG writes string attributes as text chunks; TIFF and JPEG drop unknown names, hence
// ImageDescription as well.
void addTextMetadata(ImageSpec& spec, const ImageMetadata& metadata, const char* colorSpace) {
  spec.attribute("Software", "Fracaleido " + toolVersion(metadata));
  spec.attribute("ImageDescription", description(metadata));
  spec.attribute("fracaleido:colorSpace", colorSpace);
  spec.attribute("fracaleido:version", toolVersion(metadata));
  spec.attribute("fracaleido:timelineHash", metadata.timelineHash);
  spec.attribute("fracaleido:timeline", metadata.timelinePath);
  spec.attribute("fracaleido:frame", std::to_string(metadata.frame));
  spec.attribute("fracaleido:timeSeconds", shortestText(metadata.timeSeconds));
}

// ---- EXR: scene-linear, with AOVs --------------------------------------------------------

// OpenEXR stores channels sorted by name whatever order they are written in; OIIO reads them
// back as R G B A Z, then other unlayered channels, then layers ("N."). Writing in that same
// order keeps the written and the read-back ImageSpec identical.
constexpr int kExrChannels = 9;  // R G B A Z steps N.X N.Y N.Z

ImageSpec exrSpec(const FrameBuffers& frame, const ImageMetadata& metadata) {
  ImageSpec spec(frame.width, frame.height, kExrChannels, TypeDesc::HALF);
  spec.channelnames = {"R", "G", "B", "A", "Z", "steps", "N.X", "N.Y", "N.Z"};
  // Depth and step counts need more than half's 11 bits of mantissa (and its 65504 limit).
  const TypeDesc h = TypeDesc::HALF, f = TypeDesc::FLOAT;
  spec.channelformats = {h, h, h, h, f, f, h, h, h};
  spec.alpha_channel = 3;
  spec.z_channel = 4;
  spec.attribute("compression", "zip");
  // Rec.709 / sRGB primaries and D65 white: the working space the renderer shades in.
  static constexpr float kRec709[8] = {0.64f, 0.33f, 0.30f, 0.60f, 0.15f, 0.06f, 0.3127f, 0.3290f};
  spec.attribute("chromaticities", TypeDesc(TypeDesc::FLOAT, 8), kRec709);
  spec.attribute("fracaleido:colorSpace", "lin_rec709");
  addTypedMetadata(spec, metadata);
  return spec;
}

// OIIO converts each float to the channel's own format (half or float) while writing.
std::vector<float> interleaveExrChannels(const FrameBuffers& frame) {
  const size_t pixels = frame.pixelCount();
  std::vector<float> out(pixels * kExrChannels);
  for (size_t i = 0; i < pixels; ++i) {
    float* px = &out[i * kExrChannels];
    for (size_t c = 0; c < 4; ++c) px[c] = frame.rgba[4 * i + c];
    px[4] = frame.depth[i];
    px[5] = frame.steps[i];
    for (size_t c = 0; c < 3; ++c) px[6 + c] = frame.normal[3 * i + c];
  }
  return out;
}

// ---- PNG / TIFF / JPEG: display-referred ---------------------------------------------------

// The display transform, in one place so that OpenColorIO can replace it: the plain sRGB
// curve (IEC 61966-2-1) on Rec.709 primaries, clamped to the displayable 0..1.
constexpr const char* kDisplayColorSpace = "sRGB";
float encodeForDisplay(float linear) {
  if (!(linear > 0.0f)) return 0.0f;  // also maps NaN to black
  return std::min(linearToSrgb(linear), 1.0f);
}

// Premultiplied colour over the background: rgb + (1 - a) * bg, then display-encoded.
std::vector<float> displayPixels(const FrameBuffers& frame, glm::vec3 background) {
  const size_t pixels = frame.pixelCount();
  std::vector<float> out(pixels * 3);
  for (size_t i = 0; i < pixels; ++i) {
    const float* px = &frame.rgba[4 * i];
    const float uncovered = 1.0f - std::clamp(px[3], 0.0f, 1.0f);
    for (int c = 0; c < 3; ++c) out[3 * i + size_t(c)] = encodeForDisplay(px[c] + uncovered * background[c]);
  }
  return out;
}

// 8-bit PNG gets a 4x4 ordered (Bayer) dither: code = floor(v * 255 + t) with t in (0, 1)
// from the pixel's place in the matrix. It averages to the exact value (no banding in smooth
// gradients), never moves a value by a full code (|error| < 1), leaves values that are
// exactly a code (0, 1, a flat background that lands on one) unchanged, and is the same on
// every run. All channels of a pixel share t so the dither adds no colour noise. JPEG is not
// dithered: its compression would smear the pattern anyway.
float bayerThreshold(size_t x, size_t y) {
  static constexpr int kBayer4[4][4] = {{0, 8, 2, 10}, {12, 4, 14, 6}, {3, 11, 1, 9}, {15, 7, 13, 5}};
  return (static_cast<float>(kBayer4[y % 4][x % 4]) + 0.5f) / 16.0f;
}

template <typename Int>
std::vector<Int> quantise(const std::vector<float>& values, size_t width, bool dither) {
  constexpr float kMax = static_cast<float>(std::numeric_limits<Int>::max());
  std::vector<Int> out(values.size());
  for (size_t i = 0; i < values.size(); ++i) {
    const size_t pixel = i / 3;
    const float threshold = dither ? bayerThreshold(pixel % width, pixel / width) : 0.5f;  // 0.5: round to nearest
    out[i] = static_cast<Int>(std::clamp(std::floor(values[i] * kMax + threshold), 0.0f, kMax));
  }
  return out;
}

ImageSpec displaySpec(const FrameBuffers& frame, ImageFormat format, const ImageMetadata& metadata) {
  const TypeDesc type = format == ImageFormat::Tiff ? TypeDesc::UINT16 : TypeDesc::UINT8;
  ImageSpec spec(frame.width, frame.height, 3, type);
  // PNG turns this into sRGB/gAMA/cHRM chunks.
  spec.attribute("oiio:ColorSpace", kDisplayColorSpace);
  if (format == ImageFormat::Jpeg) spec.attribute("compression", "jpeg:95");
  if (format == ImageFormat::Tiff) spec.attribute("compression", "zip");
  addTextMetadata(spec, metadata, kDisplayColorSpace);
  return spec;
}

// ---- Writing -------------------------------------------------------------------------------

void writeWithOiio(const AtomicFile& file, ImageFormat format, const ImageSpec& spec, TypeDesc type,
                   const void* pixels) {
  const std::string where = "cannot write '" + file.finalPath().string() + "': ";
  auto out = OIIO::ImageOutput::create(oiioFormatName(format));
  if (!out) throw Failure(where + OIIO::geterror());
  if (!out->open(file.tempPath().string(), spec)) throw Failure(where + out->geterror());
  if (!out->write_image(type, pixels)) {
    const std::string error = out->geterror();
    out->close();
    throw Failure(where + error);
  }
  if (!out->close()) throw Failure(where + out->geterror());
}

}  // namespace

std::optional<ImageFormat> imageFormatForPath(const fs::path& path) {
  const std::string extension = lowercase(path.extension().string());
  if (extension == ".exr") return ImageFormat::Exr;
  if (extension == ".png") return ImageFormat::Png;
  if (extension == ".tif" || extension == ".tiff") return ImageFormat::Tiff;
  if (extension == ".jpg" || extension == ".jpeg") return ImageFormat::Jpeg;
  return std::nullopt;
}

void writeImage(const fs::path& path, const FrameBuffers& frame, const ImageWriteSettings& settings) {
  const ImageFormat format = formatOrUsageError(path);
  checkBufferSizes(frame, format);

  AtomicFile file(path);  // removes its temporary file again if anything below throws
  if (format == ImageFormat::Exr) {
    const std::vector<float> pixels = interleaveExrChannels(frame);
    writeWithOiio(file, format, exrSpec(frame, settings.metadata), TypeDesc::FLOAT, pixels.data());
  } else {
    const std::vector<float> display = displayPixels(frame, settings.backgroundLinear);
    const ImageSpec spec = displaySpec(frame, format, settings.metadata);
    const auto width = static_cast<size_t>(frame.width);
    if (format == ImageFormat::Tiff) {
      writeWithOiio(file, format, spec, TypeDesc::UINT16, quantise<uint16_t>(display, width, false).data());
    } else {
      const bool dither = format == ImageFormat::Png;
      writeWithOiio(file, format, spec, TypeDesc::UINT8, quantise<uint8_t>(display, width, dither).data());
    }
  }
  file.commit();
}

}  // namespace fracaleido::output
