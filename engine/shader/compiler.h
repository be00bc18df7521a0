#pragma once
// GLSL -> SPIR-V at run time through glslang, with an on-disk cache keyed by a hash of the
// final source (and of the compiler settings), so a second run skips compilation.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "shader/codegen.h"

namespace fracaleido::shader {

struct CompiledShader {
  std::vector<uint32_t> spirv;
  std::string cacheKey;    // 16 hex digits
  bool fromCache = false;  // true when the SPIR-V came from the disk cache
};

// $FRACALEIDO_CACHE_DIR if set, else $XDG_CACHE_HOME/fracaleido/spirv, else ~/.cache/fracaleido/spirv.
std::filesystem::path defaultSpirvCacheDir();

class ShaderCompiler {
 public:
  // cacheDir = nullopt disables the disk cache. The cache is best-effort: an unwritable
  // cache directory costs speed, never a failed render.
  explicit ShaderCompiler(std::optional<std::filesystem::path> cacheDir = defaultSpirvCacheDir());

  // Throws InternalError when the generated source does not compile: that is a bug, and the
  // message names the template file and line (via #line) and quotes the offending line.
  CompiledShader compile(const ShaderSource& source) const;

 private:
  std::optional<std::filesystem::path> cacheDir_;
};

}  // namespace fracaleido::shader
