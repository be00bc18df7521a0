#pragma once
// What a pass binds, by name: the one list that its GLSL declarations and the renderer's bind
// group both come from, so no binding number is written by hand on either side. Bindings 0
// and 1 are always the frame block (shaders/frame_blocks.glsl); a pass's own follow from 2
// in list order. The generated code (//@inject BINDINGS) declares each storage image and
// defines FRAC_<NAME>_BINDING for each storage buffer, whose block its .glsl file declares
// (hit_list.glsl, block_list.glsl); render::bindPass takes the resources by the same names.
#include <string>
#include <vector>

namespace fracaleido::shader {

enum class TexelFormat { Rgba32f, Rgba16f };
enum class ImageAccess { Read, Write, ReadWrite };

struct PassBinding {
  enum class Kind { Image, Buffer };
  Kind kind;
  std::string name;                             // an image's GLSL name; a buffer's NAME in FRAC_NAME_BINDING
  TexelFormat format = TexelFormat::Rgba32f;    // images only
  ImageAccess access = ImageAccess::ReadWrite;  // images only
  std::string comment;                          // images: what it holds, for the generated declaration
};
using PassBindings = std::vector<PassBinding>;

inline constexpr int kFirstPassBinding = 2;  // after the frame block's two views

PassBinding imageBinding(std::string name, TexelFormat format, ImageAccess access, std::string comment = {});
PassBinding bufferBinding(std::string name);

// The GLSL for //@inject BINDINGS: a layout declaration per image, a #define per buffer.
std::string bindingDeclarations(const PassBindings& bindings);

// Each frame pass's list (the generators inject it; its ShaderSource carries it).
PassBindings coneBindings();
// `inParts`: a first or rest part of a march in parts (MarchPart), which keeps its rays going in
// the continuation image; `glow`: each ray's smallest DE into gGlow.
PassBindings marchBindings(bool inParts, bool glow = false);
PassBindings surfaceBindings();
PassBindings shadowBindings();
PassBindings hbaoBindings();
PassBindings aoBlurBindings();
PassBindings shadeBindings(bool aovOutputs);

}  // namespace fracaleido::shader
