// fracaleido-bench: the slim benchmark binary. Renders benchmark timelines through the
// engine's FrameRenderer and prints per-pass GPU-timestamp times, DE evaluations per second
// and the march kernel's FLOP rate against the device's measured FMA peak, and the ceiling of
// that rate: each scene's DE alone, every lane busy (de_ceiling.h). Links only
// core, fractal, scene, timeline, shader, gpu and render (no OIIO, OCIO or libav), glslang and
// yaml-cpp statically, so it runs on a machine with nothing but a Vulkan loader and driver.
//
//   fracaleido-bench [--resolution WxH]... [--frames N] [--warm-up K] [--march-rays 2|4|8] [--device D] [--no-peak]
//                    [--no-ceiling] [--json FILE] TIMELINE...
//
// Prints a Markdown table; --json writes the same figures as one JSON object (tools/bench/run
// reads it). Exit 2 on bad flags or timelines, 1 on failures while rendering.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "core/errors.h"
#include "de_ceiling.h"
#include "fma_peak.h"
#include "gpu/context.h"
#include "scene_bench.h"
#include "shader/compiler.h"
#include "timeline/timeline.h"

namespace fracaleido::bench {
namespace {

constexpr int kExitBadInput = 2;
constexpr int kExitFailure = 1;

glm::ivec2 parseResolution(const std::string& text) {
  int w = 0, h = 0;
  char tail = 0;
  if (std::sscanf(text.c_str(), "%dx%d%c", &w, &h, &tail) != 2 || w < 1 || h < 1 || w > 16384 || h > 16384)
    throw UsageError("--resolution", "expected WIDTHxHEIGHT, e.g. 1280x720 (each 1-16384), got '" + text + "'");
  return {w, h};
}

std::string jsonString(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    if (static_cast<unsigned char>(c) < 0x20) continue;
    out += c;
  }
  return out + "\"";
}

std::string num(double v) {
  std::ostringstream s;
  s.precision(6);
  s << v;
  return s.str();
}

std::string sceneJson(const SceneBench& r, double peak) {
  const double ms = 1e3;
  std::ostringstream s;
  s << "{\"scene\": " << jsonString(r.scene) << ", \"width\": " << r.resolution.x << ", \"height\": " << r.resolution.y
    << ", \"frames\": " << r.frames << ", \"wall_ms\": " << num(r.wallSeconds * ms)
    << ", \"wall_sum_ms\": " << num(r.wallSumSeconds * ms) << ", \"gpu_ms\": {\"cone\": " << num(r.gpu.cone * ms)
    << ", \"march\": " << num((r.gpu.march + r.gpu.marchRest) * ms) << ", \"march_rest\": " << num(r.gpu.marchRest * ms)
    << ", \"surface\": " << num(r.gpu.surface * ms) << ", \"shadow\": " << num(r.gpu.shadow * ms)
    << ", \"hbao\": " << num(r.gpu.hbao * ms) << ", \"blur\": " << num(r.gpu.blur * ms)
    << ", \"shade\": " << num(r.gpu.shade * ms) << ", \"copy\": " << num(r.gpu.copy * ms)
    << ", \"total\": " << num(r.gpuTotalSeconds * ms) << "}"
    << ", \"gpu_frames_per_second\": " << num(r.gpuTotalSeconds > 0 ? 1 / r.gpuTotalSeconds : 0)
    << ", \"de_per_frame\": {\"march\": " << num(r.de.march / r.frames)
    << ", \"normal\": " << num(r.de.normal / r.frames) << ", \"trap\": " << num(r.de.trap / r.frames)
    << ", \"de_ao\": " << num(r.de.deAo / r.frames) << ", \"total\": " << num(r.de.total() / r.frames)
    << ", \"hit_samples\": " << num(r.de.hitSamples / r.frames) << "}"
    << ", \"de_per_second\": " << num(r.deRate()) << ", \"flops_per_de\": " << num(r.flopsPerDe)
    << ", \"marched_block_share\": " << num(r.frameBlocks > 0 ? r.marchedBlocks / r.frameBlocks : 0)
    << ", \"continued_ray_share\": " << num(r.framePixels > 0 ? r.continuedRays / r.framePixels : 0)
    << ", \"march_flops_per_second\": " << num(r.marchFlopRate())
    << ", \"march_share_of_peak\": " << num(peak > 0 ? r.marchFlopRate() / peak : 0) << "}";
  return s.str();
}

struct SceneCeiling {
  std::string scene;
  DeCeiling ceiling;
};

std::string ceilingJson(const SceneCeiling& c, double peak) {
  std::ostringstream s;
  s << "{\"scene\": " << jsonString(c.scene) << ", \"rays\": " << c.ceiling.rays
    << ", \"de_per_second\": " << num(c.ceiling.deRate()) << ", \"flops_per_de\": " << num(c.ceiling.flopsPerDe)
    << ", \"flops_per_second\": " << num(c.ceiling.flopRate())
    << ", \"share_of_peak\": " << num(peak > 0 ? c.ceiling.flopRate() / peak : 0) << "}";
  return s.str();
}

// Each timeline's DE alone (at its first frame's parameters) in chains of two, four and eight.
std::vector<SceneCeiling> measureCeilings(gpu::Context& context, const shader::ShaderCompiler& compiler,
                                          const std::vector<std::string>& timelines, double peak) {
  std::vector<SceneCeiling> ceilings;
  std::printf(
      "\nThe DE alone, every lane busy (the ceiling of the march's rate):\n"
      "| scene | chains | DE/s | GFLOP/s | of peak |\n|---|---|---|---|---|\n");
  for (const std::string& t : timelines) {
    const timeline::Timeline timeline = timeline::loadTimelineFile(t);
    const fractal::FractalParams params = timeline::evaluate(timeline, 0.0).fractal;
    for (int rays : {2, 4, 8}) {
      const SceneCeiling c{std::filesystem::path(t).filename().string(),
                           measureDeCeiling(context, compiler, params, rays)};
      std::printf("| %s | %d | %.3g | %.2f | %.1f %% |\n", c.scene.c_str(), rays, c.ceiling.deRate(),
                  c.ceiling.flopRate() * 1e-9, peak > 0 ? 100 * c.ceiling.flopRate() / peak : 0);
      std::fflush(stdout);
      ceilings.push_back(c);
    }
  }
  return ceilings;
}

int run(int argc, char** argv) {
  CLI::App app{"fracaleido-bench: GPU-timestamp times of benchmark timelines", "fracaleido-bench"};
  std::vector<std::string> timelines, resolutions;
  SceneBenchOptions options;
  std::string device, jsonPath;
  bool noPeak = false, noCeiling = false;
  app.add_option("timelines", timelines, "benchmark timelines (tools/bench/scenes/*.yaml)")->required();
  // One value per --resolution: without this a repeated option swallows the timelines after it.
  app.add_option("--resolution", resolutions, "WxH, repeatable (default: 1280x720)")->allow_extra_args(false);
  app.add_option("--frames", options.frames, "timed frames per scene and resolution (median reported)")
      ->check(CLI::Range(1, 100000));
  app.add_option("--warm-up", options.warmUp, "untimed frames first")->check(CLI::Range(0, 1000));
  app.add_option("--march-rays", options.marchRays,
                 "pixels per march invocation, 2, 4 or 8 (default: the renderer's choice)")
      ->check(CLI::IsMember({2, 4, 8}));
  app.add_option("--device", device, "Vulkan device: index or part of its name");
  app.add_flag("--no-peak", noPeak, "skip the FMA peak measurement");
  app.add_flag("--no-ceiling", noCeiling, "skip the DE-alone ceiling of each scene");
  app.add_option("--json", jsonPath, "also write the figures to FILE as JSON");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);
    std::cerr << "fracaleido-bench: error: " << e.what() << "\n";
    return kExitBadInput;
  }
  try {
    std::vector<glm::ivec2> sizes;
    for (const std::string& r : resolutions) sizes.push_back(parseResolution(r));
    if (sizes.empty()) sizes.push_back({1280, 720});
    gpu::Context context(gpu::ContextOptions{.device = device});
    const shader::ShaderCompiler compiler;
    const PeakResult peak = noPeak ? PeakResult{} : measureFmaPeak(context, compiler);
    std::vector<SceneBench> results;
    std::printf("%s; %d timed frames after %d warm-up; device milliseconds per frame (GPU timestamps), medians\n",
                context.device().name.c_str(), options.frames, options.warmUp);
    if (!noPeak) std::printf("FMA peak: %.1f GFLOP/s\n", peak.flopsPerSecond * 1e-9);
    std::printf(
        "| scene | resolution | cone | march | rest | surface | shadow | hbao | blur | shade | copy | total | frames/s "
        "| "
        "wall ms | DE/s | march GFLOP/s | of peak "
        "|\n|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
    for (const std::string& t : timelines)
      for (const glm::ivec2 size : sizes) {
        options.resolution = size;
        const SceneBench r = benchScene(context, compiler, t, options);
        results.push_back(r);
        std::printf(
            "| %s | %dx%d | %.2f | %.2f | %.2f | %.2f | %.2f | %.2f | %.2f | %.2f | %.2f | %.2f | %.1f | %.1f | %.3g | "
            "%.2f | %.1f %% |\n",
            r.scene.c_str(), size.x, size.y, r.gpu.cone * 1e3, (r.gpu.march + r.gpu.marchRest) * 1e3,
            r.gpu.marchRest * 1e3, r.gpu.surface * 1e3, r.gpu.shadow * 1e3, r.gpu.hbao * 1e3, r.gpu.blur * 1e3,
            r.gpu.shade * 1e3, r.gpu.copy * 1e3, r.gpuTotalSeconds * 1e3,
            r.gpuTotalSeconds > 0 ? 1 / r.gpuTotalSeconds : 0, r.wallSeconds * 1e3, r.deRate(),
            r.marchFlopRate() * 1e-9, peak.flopsPerSecond > 0 ? 100 * r.marchFlopRate() / peak.flopsPerSecond : 0);
        std::fflush(stdout);
      }
    const std::vector<SceneCeiling> ceilings =
        noCeiling ? std::vector<SceneCeiling>{} : measureCeilings(context, compiler, timelines, peak.flopsPerSecond);
    if (!jsonPath.empty()) {
      // Under a temporary name, then renamed: a reader never sees half a file.
      const std::string partial = jsonPath + ".partial";
      std::ofstream out(partial);
      out << "{\"device\": " << jsonString(context.device().name)
          << ", \"driver\": " << jsonString(context.device().driver)
          << ", \"peak_flops_per_second\": " << num(peak.flopsPerSecond) << ", \"scenes\": [";
      for (size_t i = 0; i < results.size(); ++i) out << (i ? ", " : "") << sceneJson(results[i], peak.flopsPerSecond);
      out << "], \"de_ceilings\": [";
      for (size_t i = 0; i < ceilings.size(); ++i)
        out << (i ? ", " : "") << ceilingJson(ceilings[i], peak.flopsPerSecond);
      out << "]}\n";
      out.close();
      if (!out) throw Failure("writing " + partial + " failed");
      std::filesystem::rename(partial, jsonPath);
    }
    return 0;
  } catch (const InputError& e) {
    std::cerr << e.what() << "\n";
    return kExitBadInput;
  } catch (const UsageError& e) {
    std::cerr << e.what() << "\n";
    return kExitBadInput;
  } catch (const std::exception& e) {
    std::cerr << "fracaleido-bench: error: " << e.what() << "\n";
    return kExitFailure;
  }
}

}  // namespace
}  // namespace fracaleido::bench

int main(int argc, char** argv) { return fracaleido::bench::run(argc, argv); }
