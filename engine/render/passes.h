#pragma once
// What every pass of engine/render builds its pipeline and dispatches with (internal).
#include <vector>

#include <glm/vec4.hpp>

#include "gpu/context.h"
#include "shader/codegen.h"
#include "shader/compiler.h"

namespace fracaleido::render {

// Workgroups covering a tile (x, y, w, h) in pixels; the shaders skip invocations outside it.
gpu::WorkGroups groupsFor(glm::ivec4 tile);

// A compute pipeline for `source`: binding 0 the frame's uniform buffer, then `images`
// storage images, and `pushBytes` of push constants.
gpu::Pipeline buildPipeline(gpu::Context& context, const shader::ShaderCompiler& compiler,
                            const shader::ShaderSource& source, int images, uint32_t pushBytes);

}  // namespace fracaleido::render
