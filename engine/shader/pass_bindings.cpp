#include "shader/pass_bindings.h"

#include "core/aovs.h"

namespace fracaleido::shader {
namespace {

constexpr TexelFormat k32 = TexelFormat::Rgba32f, k16 = TexelFormat::Rgba16f;
constexpr ImageAccess kRead = ImageAccess::Read, kWrite = ImageAccess::Write, kReadWrite = ImageAccess::ReadWrite;

std::string formatName(TexelFormat format) { return format == TexelFormat::Rgba16f ? "rgba16f" : "rgba32f"; }

std::string accessQualifier(ImageAccess access) {
  switch (access) {
    case ImageAccess::Read:
      return "readonly ";
    case ImageAccess::Write:
      return "writeonly ";
    case ImageAccess::ReadWrite:
      return "";
  }
  return "";
}

}  // namespace

PassBinding imageBinding(std::string name, TexelFormat format, ImageAccess access, std::string comment) {
  return {PassBinding::Kind::Image, std::move(name), format, access, std::move(comment)};
}

PassBinding bufferBinding(std::string name) {
  return {PassBinding::Kind::Buffer, std::move(name), TexelFormat::Rgba32f, ImageAccess::ReadWrite, {}};
}

std::string bindingDeclarations(const PassBindings& bindings) {
  std::string code;
  int binding = kFirstPassBinding;
  for (const PassBinding& b : bindings) {
    const std::string number = std::to_string(binding++);
    if (b.kind == PassBinding::Kind::Buffer) {
      code += "#define FRAC_" + b.name + "_BINDING " + number + "\n";
      continue;
    }
    if (!b.comment.empty()) code += "// " + b.comment + "\n";
    code += "layout(set = 0, binding = " + number + ", " + formatName(b.format) + ") uniform " +
            accessQualifier(b.access) + "image2D " + b.name + ";\n";
  }
  return code;
}

PassBindings coneBindings() {
  return {imageBinding("coneImage", k32, kWrite, "per block: x where its rays may start, y the cone's DE evaluations"),
          imageBinding("gSurface", k32, kWrite), bufferBinding("BLOCK_LIST")};
}

PassBindings marchBindings(bool inParts, bool glow) {
  PassBindings bindings{imageBinding("gSurface", k32, kWrite),
                        imageBinding("coneImage", k32, kRead, "where each block's rays start (march_cone.comp)")};
  if (inParts)
    bindings.push_back(imageBinding("continuation", k32, kReadWrite,
                                    "the lists of the rays a part left going, one texel each (saveRay), in the order "
                                    "they came: list k in the half k % 2 (one is read while the next is written)"));
  if (glow) bindings.push_back(imageBinding("gGlow", k32, kReadWrite, "x: the smallest DE of each marched ray (glow)"));
  bindings.push_back(bufferBinding("HIT_LIST"));
  bindings.push_back(bufferBinding("BLOCK_LIST"));
  return bindings;
}

PassBindings surfaceBindings() {
  return {imageBinding("gSurface", k32, kRead), imageBinding("gNormal", k16, kWrite),
          imageBinding("gTrap", k32, kWrite), imageBinding("aoImage", k16, kWrite), bufferBinding("HIT_LIST")};
}

PassBindings shadowBindings() {
  return {imageBinding("gSurface", k32, kRead), imageBinding("gNormal", k16, kRead),
          imageBinding("gShadow", k16, kWrite, "each hit's shadows: lights 0-3, a component each (shadow.comp)"),
          imageBinding("gShadowMore", k16, kWrite, "lights 4-7"), bufferBinding("HIT_LIST")};
}

PassBindings hbaoBindings() {
  return {imageBinding("gSurface", k32, kRead), imageBinding("gNormal", k16, kRead),
          imageBinding("aoImage", k16, kWrite), bufferBinding("HIT_LIST")};
}

PassBindings aoBlurBindings() {
  return {imageBinding("aoIn", k16, kRead), imageBinding("aoOut", k16, kWrite), bufferBinding("HIT_LIST")};
}

PassBindings shadeBindings(bool aovOutputs) {
  PassBindings bindings{imageBinding("gSurface", k32, kRead), imageBinding("gNormal", k16, kRead),
                        imageBinding("gTrap", k32, kRead),    imageBinding("aoImage", k16, kRead),
                        imageBinding("gShadow", k16, kRead),  imageBinding("gShadowMore", k16, kRead),
                        imageBinding("gGlow", k32, kRead),    imageBinding("accColor", k32, kReadWrite)};
  if (aovOutputs)
    for (std::string_view name : kAovImageNames)
      bindings.push_back(imageBinding(std::string(name), k32, kReadWrite, "AOV image (core/aovs.h)"));
  bindings.push_back(bufferBinding("HIT_LIST"));
  return bindings;
}

}  // namespace fracaleido::shader
