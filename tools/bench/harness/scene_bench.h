#pragma once
// Times one benchmark timeline at one resolution through the engine's FrameRenderer, exactly
// as a render to PNG or video does (same shaders, same passes, no AOVs), and counts its
// distance-estimator work from a second, untimed render of each frame with the AOVs.
#include <filesystem>
#include <string>

#include <glm/vec2.hpp>

#include "de_count.h"
#include "gpu/context.h"
#include "render/frame_renderer.h"
#include "shader/compiler.h"

namespace fracaleido::bench {

struct SceneBenchOptions {
  glm::ivec2 resolution{1280, 720};
  int frames = 5;     // timed frames (an animation's frames in turn, cycling; a still repeated)
  int warmUp = 1;     // untimed frames first (after FrameRenderer::warmUp)
  int marchRays = 0;  // render::RendererOptions::marchRays (0: the renderer's choice)
};

struct SceneBench {
  std::string scene;  // file name without folder
  glm::ivec2 resolution{0};
  int frames = 0;
  // Medians over the timed frames.
  double wallSeconds = 0;      // render() on the host clock: passes, waits and read-back
  render::GpuPassSeconds gpu;  // each pass's median
  double gpuTotalSeconds = 0;  // median of the frames' summed device time
  // Sums over the timed frames.
  double wallSumSeconds = 0;
  DeCount de;
  double marchedBlocks = 0;  // cone blocks the march marched (RenderTimings::marchedBlocks)
  double frameBlocks = 0;    // the frames' cone blocks, times their samples
  double continuedRays = 0;  // rays the march's second part marched on (RenderTimings::continuedRays)
  double framePixels = 0;    // the frames' pixels, times their samples
  double marchSeconds = 0;   // device time of the cone, march and surface passes (all evaluate the DE)
  double flopsPerDe = 0;     // flop_table.h, longest path
  double deRate() const { return marchSeconds > 0 ? de.total() / marchSeconds : 0; }  // per device second
  double marchFlopRate() const { return deRate() * flopsPerDe; }
};

SceneBench benchScene(gpu::Context& context, const shader::ShaderCompiler& compiler,
                      const std::filesystem::path& timeline, const SceneBenchOptions& options);

}  // namespace fracaleido::bench
