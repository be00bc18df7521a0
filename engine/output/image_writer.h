#pragma once
// Still images and image-sequence frames, through OpenImageIO (kept out of this header).
// The format follows the extension; see design.md, "Output contract":
//  - EXR is scene-linear with AOVs: R G B A (half, RGB premultiplied, no background),
//    Z (float, +inf on a miss), N.X N.Y N.Z (half), steps (float); zip compression;
//    Rec.709 chromaticities and fracaleido:* metadata.
//  - PNG (8-bit), TIFF (16-bit), JPEG (8-bit, quality 95) are display-referred RGB: the
//    fractal composited over the background, then encoded for an sRGB display.
#include <filesystem>
#include <optional>
#include <string>

#include <glm/vec3.hpp>

#include "core/frame_buffers.h"

namespace fracaleido::output {

enum class ImageFormat { Exr, Png, Tiff, Jpeg };

// By extension, case-insensitive: .exr .png .tif .tiff .jpg .jpeg; nullopt otherwise.
std::optional<ImageFormat> imageFormatForPath(const std::filesystem::path& path);

// Written into every image (as typed attributes in EXR, as text where the format allows).
struct ImageMetadata {
  std::string toolVersion;   // empty: this build's version
  std::string timelineHash;  // 16 hex digits (core/hash.h)
  std::string timelinePath;  // as the user named it
  int frame = 0;
  double timeSeconds = 0;
};

struct ImageWriteSettings {
  glm::vec3 backgroundLinear{0};  // scene-linear; composited under the fractal in PNG/TIFF/JPEG only
  ImageMetadata metadata;
};

// Writes `frame` to `path` under a temporary name in the same folder, then renames it, so the
// final name only ever holds a complete image; an existing file is replaced atomically.
// Throws UsageError("-o", ...) for an unsupported extension (before touching the disk),
// Failure for I/O errors (missing or unwritable folder, full disk), InternalError when the
// buffers' sizes do not match width x height.
void writeImage(const std::filesystem::path& path, const FrameBuffers& frame, const ImageWriteSettings& settings);

}  // namespace fracaleido::output
