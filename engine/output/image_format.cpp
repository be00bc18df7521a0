#include "output/image_format.h"

#include <algorithm>
#include <cctype>
#include <string>
#include <vector>

#include "core/errors.h"

namespace fracaleido::output {
namespace {

namespace fs = std::filesystem;

// The formats (image_format.h). The writer's per-format code is in image_writer.cpp.
constexpr std::array kFormats = {
    ImageFormatInfo{ImageFormat::Exr, "EXR", {".exr", ""}, "openexr", true, {0, 0}},
    ImageFormatInfo{ImageFormat::Png, "PNG", {".png", ""}, "png", false, {8, 16}},
    ImageFormatInfo{ImageFormat::Tiff, "TIFF", {".tif", ".tiff"}, "tiff", false, {16, 8}},
    ImageFormatInfo{ImageFormat::Jpeg, "JPEG", {".jpg", ".jpeg"}, "jpeg", false, {8, 0}},
};

std::string lowercase(std::string text) {
  std::transform(text.begin(), text.end(), text.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return text;
}

// "a, b, c or d" (conjunction "or"), "a and b" (conjunction "and")
std::string listed(const std::vector<std::string>& items, const std::string& conjunction) {
  std::string text;
  for (size_t i = 0; i < items.size(); ++i)
    text += (i == 0 ? "" : i + 1 == items.size() ? " " + conjunction + " " : ", ") + items[i];
  return text;
}

bool holdsBits(const ImageFormatInfo& info, int bits) {
  return bits != 0 && std::find(info.bits.begin(), info.bits.end(), bits) != info.bits.end();
}

}  // namespace

std::span<const ImageFormatInfo> imageFormats() { return kFormats; }

const ImageFormatInfo& imageFormatInfo(ImageFormat format) {
  for (const ImageFormatInfo& info : kFormats)
    if (info.format == format) return info;
  throw InternalError("internal error: imageFormatInfo: a format without a row");
}

std::optional<ImageFormat> imageFormatForPath(const fs::path& path) {
  const std::string extension = lowercase(path.extension().string());
  if (extension.empty()) return std::nullopt;
  for (const ImageFormatInfo& info : kFormats)
    if (std::find(info.extensions.begin(), info.extensions.end(), extension) != info.extensions.end())
      return info.format;
  return std::nullopt;
}

std::string supportedImageExtensions() {
  std::vector<std::string> extensions;
  for (const ImageFormatInfo& info : kFormats) extensions.emplace_back(info.extensions[0]);
  return listed(extensions, "or");
}

ImageFormat imageFormatOrUsageError(const fs::path& path) {
  if (const std::optional<ImageFormat> format = imageFormatForPath(path)) return *format;
  const std::string expected = " (expected " + supportedImageExtensions() + ")";
  const std::string extension = path.extension().string();
  if (extension.empty()) throw UsageError("-o", "output file '" + path.string() + "' has no extension" + expected);
  throw UsageError("-o", "unsupported output extension '" + extension + "'" + expected);
}

bool writesAovs(ImageFormat format) { return imageFormatInfo(format).sceneLinear; }

int displayBitsOf(ImageFormat format, int requested) {
  return requested != 0 ? requested : imageFormatInfo(format).bits[0];
}

void checkDisplayBits(ImageFormat format, int bits) {
  if (bits == 0) return;
  const ImageFormatInfo& info = imageFormatInfo(format);
  if (holdsBits(info, bits)) return;
  if (info.sceneLinear) {
    std::vector<std::string> choosing;  // the formats with a depth to choose
    for (const ImageFormatInfo& other : kFormats)
      if (other.bits[1] != 0) choosing.emplace_back(other.name);
    throw UsageError("--bit-depth", "is for " + listed(choosing, "and") + "; " + std::string(info.name) +
                                        " keeps half and float channels");
  }
  if (info.bits[1] == 0)
    throw UsageError("--bit-depth", std::string(info.name) + " holds " + std::to_string(info.bits[0]) + " bits only");
  throw UsageError("--bit-depth", "expected " + std::to_string(std::min(info.bits[0], info.bits[1])) + " or " +
                                      std::to_string(std::max(info.bits[0], info.bits[1])) + ", got " +
                                      std::to_string(bits));
}

}  // namespace fracaleido::output
