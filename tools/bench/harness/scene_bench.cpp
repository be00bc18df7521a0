#include "scene_bench.h"

#include <algorithm>
#include <chrono>
#include <vector>

#include "flop_table.h"
#include "render/passes.h"
#include "timeline/timeline.h"

namespace fracaleido::bench {

namespace {

double median(std::vector<double> values) {
  if (values.empty()) return 0;
  std::sort(values.begin(), values.end());
  const size_t n = values.size();
  return n % 2 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

}  // namespace

SceneBench benchScene(gpu::Context& context, const shader::ShaderCompiler& compiler, const std::filesystem::path& path,
                      const SceneBenchOptions& options) {
  timeline::Timeline timeline = timeline::loadTimelineFile(path);
  timeline.output.resolution.value = options.resolution;
  const int frameCount = std::max(1, timeline::frameCount(timeline));
  // As `render` of that many frames would (the march's rays per invocation, render/passes.h).
  const render::RendererOptions rendererOptions{.marchRays = options.marchRays, .plannedFrames = options.warmUp + options.frames};
  render::FrameRenderer renderer(context, compiler, timeline::operatorStack(timeline), options.resolution,
                                 rendererOptions);
  renderer.warmUp(timeline::evaluate(timeline, 0.0));

  SceneBench result;
  result.scene = path.filename().string();
  result.resolution = options.resolution;
  result.frames = options.frames;
  std::vector<double> wall, total, cone, march, marchRest, surface, hbao, blur, shade, copy;
  for (int i = 0; i < options.warmUp + options.frames; ++i) {
    const int frame = std::max(0, i - options.warmUp) % frameCount;
    const scene::FrameState state = timeline::evaluate(timeline, timeline::frameTime(timeline, frame));
    const auto start = std::chrono::steady_clock::now();
    const FrameBuffers buffers = renderer.render(state);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (i < options.warmUp) continue;
    const render::GpuPassSeconds& g = renderer.lastTimings().gpu;
    wall.push_back(seconds);
    result.wallSumSeconds += seconds;
    total.push_back(g.total());
    cone.push_back(g.cone), march.push_back(g.march), marchRest.push_back(g.marchRest), surface.push_back(g.surface), hbao.push_back(g.hbao), blur.push_back(g.blur), shade.push_back(g.shade);
    copy.push_back(g.copy);
    const DeCount count = countDeEvaluations(buffers, state);
    result.de.march += count.march, result.de.normal += count.normal, result.de.trap += count.trap;
    result.de.deAo += count.deAo, result.de.hitSamples += count.hitSamples;
    result.marchSeconds += g.cone + g.march + g.marchRest + g.surface;
    result.marchedBlocks += static_cast<double>(renderer.lastTimings().marchedBlocks);
    const glm::ivec2 blocks = render::coneBlocks(state.resolution);
    result.frameBlocks += static_cast<double>(blocks.x) * blocks.y * state.march.samples;
    result.continuedRays += static_cast<double>(renderer.lastTimings().continuedRays);
    result.framePixels += static_cast<double>(state.resolution.x) * state.resolution.y * state.march.samples;
    // Constant for a timeline: the iteration count and the stack are not animatable.
    result.flopsPerDe = flopsPerDistanceEstimate(state.fractal);
  }
  result.wallSeconds = median(wall);
  result.gpuTotalSeconds = median(total);
  result.gpu = {.cone = median(cone), .march = median(march), .marchRest = median(marchRest), .surface = median(surface),
                .hbao = median(hbao), .blur = median(blur), .shade = median(shade), .copy = median(copy)};
  return result;
}

}  // namespace fracaleido::bench
