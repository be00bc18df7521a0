// The image formats by extension and what each can hold: the checks a job makes before any
// work. This part of image_writer.h needs no OpenImageIO; the writing is in image_writer.cpp.
#include <algorithm>
#include <cctype>
#include <string>

#include "core/errors.h"
#include "output/image_writer.h"

namespace fracaleido::output {
namespace {

namespace fs = std::filesystem;

std::string lowercase(std::string text) {
  std::transform(text.begin(), text.end(), text.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return text;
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

bool writesAovs(ImageFormat format) { return format == ImageFormat::Exr; }

int displayBitsOf(ImageFormat format, int requested) {
  if (requested != 0) return requested;
  return format == ImageFormat::Tiff ? 16 : 8;
}

void checkDisplayBits(ImageFormat format, int bits) {
  if (bits == 0) return;
  if (format == ImageFormat::Exr)
    throw UsageError("--bit-depth", "is for PNG and TIFF; EXR keeps half and float channels");
  if (format == ImageFormat::Jpeg && bits != 8) throw UsageError("--bit-depth", "JPEG holds 8 bits only");
  if (bits != 8 && bits != 16) throw UsageError("--bit-depth", "expected 8 or 16, got " + std::to_string(bits));
}

}  // namespace fracaleido::output
