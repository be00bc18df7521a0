#include "scene_bench.h"

#include <algorithm>
#include <chrono>
#include <map>
#include <vector>

#include "core/errors.h"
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
  // As `render` of that many frames to PNG or video would (no AOVs; the march's rays per
  // invocation, render/passes.h). The DE count needs the steps AOV, so a second renderer, the
  // same but for the AOVs, renders each frame once more, untimed: it marches the same rays
  // (tests/gpu: the colour bit for bit), and the timed frames pay nothing for the AOVs.
  const render::RendererOptions rendererOptions{
      .aovs = false, .marchRays = options.marchRays, .plannedFrames = options.warmUp + options.frames};
  render::RendererOptions countingOptions = rendererOptions;
  countingOptions.aovs = true;
  const fractal::OperatorStack stack = timeline::operatorStack(timeline);
  render::FrameRenderer renderer(context, compiler, stack, options.resolution, rendererOptions);
  render::FrameRenderer counter(context, compiler, stack, options.resolution, countingOptions);
  renderer.warmUp(timeline::evaluate(timeline, 0.0));
  std::map<int, DeCount> counts;  // per frame of the timeline: the frames cycle

  SceneBench result;
  result.scene = path.filename().string();
  result.resolution = options.resolution;
  result.frames = options.frames;
  std::vector<double> wall, total, cone, march, marchRest, surface, shadow, hbao, blur, shade, copy;
  for (int i = 0; i < options.warmUp + options.frames; ++i) {
    const int frame = std::max(0, i - options.warmUp) % frameCount;
    const scene::FrameState state = timeline::evaluate(timeline, timeline::frameTime(timeline, frame));
    const auto start = std::chrono::steady_clock::now();
    renderer.render(state);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (i < options.warmUp) continue;
    if (!counts.contains(frame)) {
      counts[frame] = countDeEvaluations(counter.render(state), state);
      // The blocks it marched must be the timed render's. (Not the continued rays: which rays
      // share a SIMD row follows the list's order, which the threads' atomics make, and so where
      // rows end their first part early; each ray's steps are the same either way.)
      if (renderer.lastTimings().marchedBlocks != counter.lastTimings().marchedBlocks)
        throw InternalError("fracaleido-bench: the counting render marched other blocks than the timed one");
    }
    const render::GpuPassSeconds& g = renderer.lastTimings().gpu;
    wall.push_back(seconds);
    result.wallSumSeconds += seconds;
    total.push_back(g.total());
    cone.push_back(g.cone), march.push_back(g.march), marchRest.push_back(g.marchRest), surface.push_back(g.surface),
        shadow.push_back(g.shadow), hbao.push_back(g.hbao), blur.push_back(g.blur), shade.push_back(g.shade);
    copy.push_back(g.copy);
    const DeCount& count = counts[frame];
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
  result.gpu = {.cone = median(cone),
                .march = median(march),
                .marchRest = median(marchRest),
                .surface = median(surface),
                .shadow = median(shadow),
                .hbao = median(hbao),
                .blur = median(blur),
                .shade = median(shade),
                .copy = median(copy)};
  return result;
}

}  // namespace fracaleido::bench
