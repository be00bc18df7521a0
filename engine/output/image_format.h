#pragma once
// The image formats, as one table (image_format.cpp): each row is a format's extensions and
// what it holds. Everything that asks about a format by its extension (the jobs' checks before
// any work, the writer, the reader, the messages that list what is supported) reads the table.
// A new format is a row there and its writer code (image_writer.cpp).
#include <array>
#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <string_view>

namespace fracaleido::output {

enum class ImageFormat { Exr, Png, Tiff, Jpeg };

struct ImageFormatInfo {
  ImageFormat format;
  std::string_view name;                       // in messages: "EXR"
  std::array<std::string_view, 2> extensions;  // lower case, with the dot; the first is the one
                                               // messages name, the second may be empty
  std::string_view oiioName;                   // OpenImageIO's name for its writer
  // Scene-linear with the AOV planes (FrameBuffers::aovs, core/aovs.h) in half and float
  // channels; otherwise display-referred RGB (composited, then the display transform).
  bool sceneLinear;
  std::array<int, 2> bits;  // display-referred: the bits per channel it holds, the first its own
                            // (when none is asked for); 0 for none
};

// Every row, in the order messages list them.
std::span<const ImageFormatInfo> imageFormats();
const ImageFormatInfo& imageFormatInfo(ImageFormat format);

// By extension, case-insensitive: .exr .png .tif .tiff .jpg .jpeg; nullopt otherwise.
std::optional<ImageFormat> imageFormatForPath(const std::filesystem::path& path);

// ".exr, .png, .tif or .jpg": the supported extensions as every message that lists them says
// it ("unsupported output extension '.bmp' (expected .exr, .png, .tif or .jpg)"), from the table.
std::string supportedImageExtensions();

// imageFormatForPath, or UsageError("-o", ...) naming the extension (or its absence) and the
// supported ones.
ImageFormat imageFormatOrUsageError(const std::filesystem::path& path);

// Whether the format writes FrameBuffers' AOV planes: the scene-linear ones (EXR). The display
// formats read rgba and background alone, so a job that writes them renders without AOVs
// (render::RendererOptions::aovs).
bool writesAovs(ImageFormat format);

// Bits per channel of a display-referred image: PNG and TIFF take 8 or 16, JPEG 8 only; EXR has
// none to choose (half and float channels). UsageError("--bit-depth", ...) otherwise; 0 (the
// format's own) is always fine.
void checkDisplayBits(ImageFormat format, int bits);

// The bits per channel a display-referred file gets: `requested`, or when 0 the format's own
// (TIFF 16, PNG and JPEG 8).
int displayBitsOf(ImageFormat format, int requested);

}  // namespace fracaleido::output
