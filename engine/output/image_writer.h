#pragma once
// Still images and image-sequence frames, through OpenImageIO (kept out of this header).
// The format follows the extension; see docs/output.md:
//  - EXR is scene-linear with AOVs: R G B A (half, RGB premultiplied, no background), then
//    the channels of each AOV plane the frame has, as core/aovs.h's table names and types
//    them (Z, float, +inf on a miss, is required; docs/shading.md, "AOVs"); zip compression;
//    the working space's chromaticities and name, and fracaleido:* metadata.
//  - PNG (8 or 16-bit), TIFF (16-bit), JPEG (8-bit, quality 95) are display-referred RGB: the
//    fractal composited over the background, then the caller's display transform (the OCIO
//    display/view transform, display_frame.h), dithered when quantised to 8 bits.
// Writing the same frame twice gives the same bytes: no clock or host name is written; a
// DateTime only when SOURCE_DATE_EPOCH asks for one (UsageError when it is not a number).
#include <array>
#include <filesystem>
#include <optional>
#include <string>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "core/frame_buffers.h"
#include "output/display_frame.h"
#include "output/image_format.h"

namespace fracaleido::output {

// The frame's camera, written into EXR only: OpenEXR's standard worldToCamera and worldToNDC
// (m44f, for row vectors; scene/camera_matrices.h makes them) and fracaleido:camera.* with the
// timeline's key names and values (docs/export.md).
struct CameraMetadata {
  glm::mat4 worldToCamera{1.0f};
  glm::mat4 worldToNdc{1.0f};
  glm::vec3 position{0};
  glm::vec3 lookAt{0};
  glm::vec3 up{0};
  float fovDegrees = 0;
  float rollDegrees = 0;
  float aperture = 0;
  float focusDistance = 0;
};

// Written into every image (as typed attributes in EXR, as text where the format allows).
struct ImageMetadata {
  std::string toolVersion;   // empty: this build's version
  std::string timelineHash;  // 16 hex digits (core/hash.h)
  std::string timelinePath;  // as the user named it
  int frame = 0;
  double timeSeconds = 0;
  double fps = 0;                          // the timeline's output.fps (encode plays frames at it); 0: not written
  std::optional<CameraMetadata> camera{};  // EXR only; nullopt: not written
};

// What EXR's scene-linear numbers are: the colour config's working space. The default is the
// built-in config's (linear Rec.709).
struct SceneColorSpace {
  std::string name = "lin_rec709";  // written as fracaleido:colorSpace
  // Rx Ry Gx Gy Bx By Wx Wy; nullopt (primaries unknown) writes no chromaticities attribute.
  std::optional<std::array<float, 8>> chromaticities =
      std::array<float, 8>{0.64f, 0.33f, 0.30f, 0.60f, 0.15f, 0.06f, 0.3127f, 0.3290f};
};

struct ImageWriteSettings {
  glm::vec3 backgroundLinear{0};    // scene-linear; composited under the fractal in PNG/TIFF/JPEG only
  DisplayTransform display;         // PNG/TIFF/JPEG: required; InternalError when missing
  int displayBits = 0;              // 0: the format's own (PNG 8, TIFF 16, JPEG 8); see checkDisplayBits
  SceneColorSpace sceneColorSpace;  // EXR only
  ImageMetadata metadata;
};

// Writes `frame` to `path` under a temporary name in the same folder, then renames it, so the
// final name only ever holds a complete image; an existing file is replaced atomically.
// Throws UsageError("-o", ...) for an unsupported extension and UsageError("--bit-depth", ...) for
// a depth the format cannot hold (both before touching the disk),
// Failure for I/O errors (missing or unwritable folder, full disk), InternalError when the
// buffers' sizes do not match width x height.
void writeImage(const std::filesystem::path& path, const FrameBuffers& frame, const ImageWriteSettings& settings);

// A frame that is display-referred already (RGB 0..1, e.g. a contact sheet of such images) as
// PNG, TIFF or JPEG, written like writeImage's display formats (atomically, dithered to 8 bits).
// Of `display` only the colour space name and encoding are used (the pixels are encoded).
// InternalError for an EXR path or a frame whose sizes disagree; otherwise as writeImage.
void writeDisplayImage(const std::filesystem::path& path, const DisplayFrame& frame, const DisplayTransform& display,
                       int displayBits, const ImageMetadata& metadata);

}  // namespace fracaleido::output
