#pragma once
// What every display-referred output (PNG, TIFF, JPEG, video) shares: the background
// composited under the fractal, then one colour transform supplied by the caller. The transform
// is the colour module's OCIO display/view processor, handed over by the job as a callback, so
// output itself knows no colour science and depends on core only.
#include <cstdint>
#include <functional>
#include <span>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "core/frame_buffers.h"

namespace fracaleido::output {

// How display-referred values encode light, for the colour tags a format has: PNG's sRGB or
// gAMA chunk, a video stream's transfer characteristic.
enum class DisplayEncoding {
  Srgb,    // IEC 61966-2-1
  Bt1886,  // Rec.709 video (a gamma 2.4 display)
  Other,   // no tag is written
};

struct DisplayTransform {
  // In place on interleaved RGB: scene-linear (background composited) -> display-encoded 0..1.
  std::function<void(std::span<float> rgb)> encode;
  std::string colorSpace;  // the display colour space's name, written as fracaleido:colorSpace
  DisplayEncoding encoding = DisplayEncoding::Other;
};

// A display-referred frame: RGB in 0..1, 3 floats per pixel, row-major, top row first.
struct DisplayFrame {
  int width = 0;
  int height = 0;
  std::vector<float> rgb;

  size_t pixelCount() const { return static_cast<size_t>(width) * static_cast<size_t>(height); }
};

// Premultiplied colour over the opaque background (rgb + (1 - a) * background, in scene-linear
// light), then transform.encode. The background is frame.background where the renderer filled
// that plane (3 per pixel), else backgroundLinear everywhere. Throws InternalError when transform.encode is empty: a
// display-referred output without a colour transform is a wiring bug, not a default.
DisplayFrame toDisplayFrame(const FrameBuffers& frame, glm::vec3 backgroundLinear, const DisplayTransform& transform);

// A display frame as a file's integer codes, 3 per pixel, row-major, top row first.
struct DisplayCodes {
  int width = 0;
  int height = 0;
  int bits = 8;                 // 8 or 16
  std::vector<uint8_t> bytes;   // when bits is 8
  std::vector<uint16_t> words;  // when bits is 16

  size_t pixelCount() const { return static_cast<size_t>(width) * static_cast<size_t>(height); }
};

// 8 bits: a 4x4 ordered (Bayer) dither; 16 bits: rounded (display_frame.cpp says why).
// InternalError for other depths or an RGB plane of the wrong size.
DisplayCodes quantiseDisplayFrame(const DisplayFrame& frame, int bits);

}  // namespace fracaleido::output
