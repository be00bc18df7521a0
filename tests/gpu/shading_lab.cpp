// shading_lab: renders the shading gallery (tools/docs-images), times each GPU pass
// (tools/bench-passes) and measures how close HBAO gets to DE-based AO, all from the shipped
// timelines with the shading settings of FrameState overridden on the command line. A
// developer's tool beside the tests, not part of the product: the timeline keys for these
// settings are proposed in docs/shading.md and wired into the timeline separately.
//
//   shading_lab view TIMELINE OUT.png [WxH] [KEY=VALUE...]
//   shading_lab agreement [WxH] [KEY=VALUE...]      HBAO vs DE-AO over both presets' hit pixels
//   shading_lab bench [WxH] [KEY=VALUE...]          GPU time of each pass, both presets (1280x720)
//   shading_lab march [WxH] [KEY=VALUE...] TIMELINE.yaml...   march and total GPU time per timeline (t = 0)
//
// KEYs (the proposed timeline names): ao.mode (hbao|de|off) ao.radius ao.directions ao.steps
// ao.strength ao.angle_bias ao.blur_radius ao.blur_sharpness render.samples render.over_relaxation coloring.mode
// (solid|orbit_trap|origin_trap|plane_trap|point_trap) coloring.palette_frequency
// coloring.palette_offset coloring.palette.{a,b,c,d} (x,y,z) fog.density (0: off) background (sRGB r,g,b)
// background.bottom camera.fov; show=ao or show=albedo writes that AOV as the picture.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "core/color_math.h"
#include "core/errors.h"
#include "gpu/context.h"
#include "job/color_setup.h"
#include "output/image_writer.h"
#include "render/frame_renderer.h"
#include "shader/compiler.h"
#include "timeline/timeline.h"

namespace fracaleido {
namespace {

namespace fs = std::filesystem;

const fs::path kTimelines = fs::path(FRACALEIDO_SOURCE_DIR) / "timelines";
const char* const kPresets[] = {"devils-hedron.yaml", "moonflake.yaml"};

[[noreturn]] void usage(const std::string& why) {
  std::fprintf(stderr, "shading_lab: %s\n(see the comment at the top of tests/gpu/shading_lab.cpp)\n", why.c_str());
  std::exit(2);
}

float number(const std::string& text) {
  char* end = nullptr;
  const float value = std::strtof(text.c_str(), &end);
  if (end == text.c_str() || *end != '\0') usage("not a number: '" + text + "'");
  return value;
}

glm::vec3 vector3(const std::string& text) {
  std::vector<float> parts;
  std::stringstream stream(text);
  for (std::string part; std::getline(stream, part, ',');) parts.push_back(number(part));
  if (parts.size() != 3) usage("expected x,y,z: '" + text + "'");
  return {parts[0], parts[1], parts[2]};
}

glm::vec3 srgbColor(const std::string& text) { return srgbToLinear(vector3(text)); }

template <class Enum>
Enum choice(const std::string& text, const std::map<std::string, Enum>& names) {
  const auto it = names.find(text);
  if (it == names.end()) usage("unknown value '" + text + "'");
  return it->second;
}

void applyOverride(scene::FrameState& s, const std::string& key, const std::string& value) {
  using Setter = std::function<void(scene::FrameState&, const std::string&)>;
  static const std::map<std::string, Setter> setters = {
      {"ao.mode",
       [](auto& f, const auto& v) {
         f.ao.enabled = v != "off";
         if (v != "off")
           f.ao.mode = choice<scene::AoMode>(v, {{"hbao", scene::AoMode::Hbao}, {"de", scene::AoMode::De}});
       }},
      {"ao.radius", [](auto& f, const auto& v) { f.ao.radius = number(v); }},
      {"ao.directions", [](auto& f, const auto& v) { f.ao.directions = static_cast<int>(number(v)); }},
      {"ao.steps", [](auto& f, const auto& v) { f.ao.steps = static_cast<int>(number(v)); }},
      {"ao.strength", [](auto& f, const auto& v) { f.ao.strength = number(v); }},
      {"ao.angle_bias", [](auto& f, const auto& v) { f.ao.angleBiasDegrees = number(v); }},
      {"ao.blur_radius", [](auto& f, const auto& v) { f.ao.blurRadius = static_cast<int>(number(v)); }},
      {"ao.blur_sharpness", [](auto& f, const auto& v) { f.ao.blurSharpness = number(v); }},
      {"render.samples", [](auto& f, const auto& v) { f.march.samples = static_cast<int>(number(v)); }},
      {"render.over_relaxation", [](auto& f, const auto& v) { f.march.overRelaxation = number(v); }},
      {"coloring.mode",
       [](auto& f, const auto& v) {
         f.coloring.mode = choice<scene::ColoringMode>(v, {{"solid", scene::ColoringMode::Solid},
                                                           {"orbit_trap", scene::ColoringMode::OrbitTrap},
                                                           {"origin_trap", scene::ColoringMode::OriginTrap},
                                                           {"plane_trap", scene::ColoringMode::PlaneTrap},
                                                           {"point_trap", scene::ColoringMode::PointTrap}});
       }},
      {"coloring.palette_frequency", [](auto& f, const auto& v) { f.coloring.paletteFrequency = number(v); }},
      {"coloring.palette_offset", [](auto& f, const auto& v) { f.coloring.paletteOffset = number(v); }},
      {"coloring.palette.a", [](auto& f, const auto& v) { f.coloring.palette.a = vector3(v); }},
      {"coloring.palette.b", [](auto& f, const auto& v) { f.coloring.palette.b = vector3(v); }},
      {"coloring.palette.c", [](auto& f, const auto& v) { f.coloring.palette.c = vector3(v); }},
      {"coloring.palette.d", [](auto& f, const auto& v) { f.coloring.palette.d = vector3(v); }},
      {"fog.density",
       [](auto& f, const auto& v) {
         f.fog.density = number(v);
         f.fog.enabled = f.fog.density > 0;
       }},
      {"background", [](auto& f, const auto& v) { f.background = srgbColor(v); }},
      {"camera.fov", [](auto& f, const auto& v) { f.camera.fovDegrees = number(v); }},
      {"background.bottom", [](auto& f, const auto& v) { f.backgroundBottom = srgbColor(v); }},
  };
  const auto it = setters.find(key);
  if (it == setters.end()) usage("unknown key '" + key + "'");
  it->second(s, value);
}

struct Options {
  glm::ivec2 resolution{320, 180};
  std::string show = "beauty";  // show=ao or show=albedo: that AOV as the picture
  std::vector<std::pair<std::string, std::string>> overrides;
};

// [WxH] [KEY=VALUE...] from args[first...].
Options parseOptions(const std::vector<std::string>& args, size_t first) {
  Options options;
  for (size_t i = first; i < args.size(); ++i) {
    const std::string& arg = args[i];
    if (arg.starts_with("show=")) {
      options.show = arg.substr(5);
    } else if (const size_t eq = arg.find('='); eq != std::string::npos) {
      options.overrides.emplace_back(arg.substr(0, eq), arg.substr(eq + 1));
    } else if (int w = 0, h = 0; std::sscanf(arg.c_str(), "%dx%d", &w, &h) == 2 && w > 0 && h > 0) {
      options.resolution = {w, h};
    } else {
      usage("expected WxH or KEY=VALUE, got '" + arg + "'");
    }
  }
  return options;
}

struct Preset {
  timeline::Timeline timeline;
  scene::FrameState frame;
};

Preset loadPreset(const fs::path& path, const Options& options) {
  Preset preset{timeline::loadTimelineFile(path), {}};
  preset.timeline.output.resolution.value = options.resolution;
  preset.frame = timeline::evaluate(preset.timeline, 0.0);
  for (const auto& [key, value] : options.overrides) applyOverride(preset.frame, key, value);
  return preset;
}

struct Lab {
  gpu::Context context{gpu::ContextOptions{}};
  shader::ShaderCompiler compiler;

  FrameBuffers render(const Preset& preset, render::RenderTimings* timings = nullptr) {
    render::FrameRenderer renderer(context, compiler, timeline::operatorStack(preset.timeline),
                                   preset.frame.resolution);
    renderer.warmUp();
    FrameBuffers frame = renderer.render(preset.frame);
    if (timings) *timings = renderer.lastTimings();
    return frame;
  }
};

// An AOV as the picture's colour, over the frame's coverage: AO as grey, albedo as it is.
void showAov(FrameBuffers& frame, const std::string& aov) {
  if (aov == "beauty") return;
  if (aov != "ao" && aov != "albedo") usage("show= takes beauty, ao or albedo");
  for (size_t i = 0; i < frame.pixelCount(); ++i)
    for (size_t c = 0; c < 3; ++c)
      frame.rgba[4 * i + c] =
          aov == "ao" ? frame.aovs[aov::kAo][i] * frame.rgba[4 * i + 3] : frame.aovs[aov::kAlbedo][3 * i + c];
}

// Display pictures through the CLI's own colour setup, composited over the background as a
// still is: the gradient's plane when the frame has one, else the uniform colour.
void writePicture(const fs::path& path, const Preset& preset, FrameBuffers frame) {
  const job::ColorSetup colors({}, &preset.timeline, job::OutputKind::Image);
  colors.toWorkingSpace(frame);
  output::ImageWriteSettings settings;
  settings.backgroundLinear = colors.toWorkingSpace(preset.frame.background);
  settings.display = colors.displayTransform(preset.frame.exposure);
  settings.sceneColorSpace = colors.sceneColorSpace();
  output::writeImage(path, frame, settings);
}

int view(const std::vector<std::string>& args) {
  if (args.size() < 3) usage("view TIMELINE OUT.png [WxH] [KEY=VALUE...]");
  const Options options = parseOptions(args, 3);
  const Preset preset = loadPreset(args[1], options);
  Lab lab;
  render::RenderTimings t;
  FrameBuffers frame = lab.render(preset, &t);
  showAov(frame, options.show);
  writePicture(args[2], preset, frame);
  std::printf("wrote %s (%.0f ms on the device)\n", args[2].c_str(), t.gpu.total() * 1e3);
  return 0;
}

// Pearson correlation of HBAO and DE-AO over the pixels both call a hit, and their means.
struct Agreement {
  double correlation = 0, meanHbao = 0, meanDe = 0, meanAbsDifference = 0;
  size_t pixels = 0;
};

Agreement agreement(const FrameBuffers& hbao, const FrameBuffers& de) {
  double sx = 0, sy = 0, sxx = 0, syy = 0, sxy = 0, sad = 0;
  size_t n = 0;
  for (size_t i = 0; i < hbao.pixelCount(); ++i) {
    if (hbao.rgba[4 * i + 3] != 1.0f || de.rgba[4 * i + 3] != 1.0f) continue;
    const double x = hbao.aovs[aov::kAo][i], y = de.aovs[aov::kAo][i];
    sx += x, sy += y, sxx += x * x, syy += y * y, sxy += x * y, sad += std::abs(x - y);
    ++n;
  }
  Agreement a;
  a.pixels = n;
  if (n == 0) return a;
  const double count = static_cast<double>(n);
  a.meanHbao = sx / count;
  a.meanDe = sy / count;
  a.meanAbsDifference = sad / count;
  const double cov = sxy / count - a.meanHbao * a.meanDe;
  const double vx = sxx / count - a.meanHbao * a.meanHbao, vy = syy / count - a.meanDe * a.meanDe;
  a.correlation = vx > 0 && vy > 0 ? cov / std::sqrt(vx * vy) : 0;
  return a;
}

constexpr int kReferenceDeSamples = 32;

int measureAgreement(const std::vector<std::string>& args) {
  const Options options = parseOptions(args, 1);
  Lab lab;
  for (const char* name : kPresets) {
    Preset preset = loadPreset(kTimelines / name, options);
    preset.frame.ao.enabled = true;
    preset.frame.ao.mode = scene::AoMode::Hbao;
    const FrameBuffers hbao = lab.render(preset);
    // The reference: DE-based AO converged in its sample count (24 and 48 agree to 0.001).
    preset.frame.ao.mode = scene::AoMode::De;
    preset.frame.ao.steps = kReferenceDeSamples;
    const FrameBuffers de = lab.render(preset);
    const Agreement a = agreement(hbao, de);
    std::printf("%-20s correlation %.3f  mean |hbao - de| %.3f  mean hbao %.3f  mean de %.3f  (%zu hit pixels)\n", name,
                a.correlation, a.meanAbsDifference, a.meanHbao, a.meanDe, a.pixels);
  }
  return 0;
}

// The smaller of each pass's times: on a shared machine the minimum over a few runs is the
// best estimate of what the pass itself costs.
render::GpuPassSeconds fastest(const render::GpuPassSeconds& a, const render::GpuPassSeconds& b) {
  return {.cone = std::min(a.cone, b.cone),
          .march = std::min(a.march, b.march),
          .hbao = std::min(a.hbao, b.hbao),
          .blur = std::min(a.blur, b.blur),
          .shade = std::min(a.shade, b.shade),
          .copy = std::min(a.copy, b.copy)};
}

int bench(const std::vector<std::string>& args) {
  Options options = parseOptions(args, 1);
  if (args.size() < 2 || args[1].find('x') == std::string::npos) options.resolution = {1280, 720};
  // Rounds over the whole table rather than repeats of one row: a burst of load from another
  // process then spoils one round of every row, not every repeat of one.
  constexpr int kRounds = 3;
  const char* const modes[] = {"off", "hbao", "de"};
  Lab lab;
  std::map<std::pair<std::string, std::string>, render::GpuPassSeconds> best;
  for (int round = 0; round < kRounds; ++round)
    for (const char* name : kPresets)
      for (const char* mode : modes) {
        Preset preset = loadPreset(kTimelines / name, options);
        applyOverride(preset.frame, "ao.mode", mode);
        render::RenderTimings t;
        lab.render(preset, &t);
        const auto key = std::make_pair(std::string(name), std::string(mode));
        best[key] = round == 0 ? t.gpu : fastest(best[key], t.gpu);
      }
  std::printf("%s, %dx%d; milliseconds of device time per pass (GPU timestamps), fastest of %d rounds\n",
              lab.context.device().name.c_str(), options.resolution.x, options.resolution.y, kRounds);
  std::printf(
      "| preset | ao | cone | march | hbao | blur | shade | copy | total |\n|---|---|---|---|---|---|---|---|---|\n");
  for (const char* name : kPresets)
    for (const char* mode : modes) {
      const render::GpuPassSeconds& g = best[{name, mode}];
      std::printf("| %s | %s | %.1f | %.0f | %.1f | %.1f | %.1f | %.1f | %.0f |\n", name, mode, g.cone * 1e3,
                  g.march * 1e3, g.hbao * 1e3, g.blur * 1e3, g.shade * 1e3, g.copy * 1e3, g.total() * 1e3);
    }
  return 0;
}

// How far a frame is from a reference frame of the same view: hit masks, depth, colour.
struct FrameDifference {
  size_t maskDiffers = 0, bothHit = 0;
  double depthMean = 0, depthMax = 0, rgbMean = 0, rgbMax = 0;
};

FrameDifference difference(const FrameBuffers& frame, const FrameBuffers& reference) {
  FrameDifference d;
  for (size_t i = 0; i < frame.pixelCount(); ++i) {
    const bool hit = frame.rgba[4 * i + 3] > 0.5f, referenceHit = reference.rgba[4 * i + 3] > 0.5f;
    d.maskDiffers += hit != referenceHit;
    for (size_t c = 0; c < 3; ++c) {
      const double e = std::abs(frame.rgba[4 * i + c] - reference.rgba[4 * i + c]);
      d.rgbMean += e;
      d.rgbMax = std::max(d.rgbMax, e);
    }
    if (!hit || !referenceHit) continue;
    ++d.bothHit;
    const float depth = frame.aovs[aov::kDepth][i], referenceDepth = reference.aovs[aov::kDepth][i];
    const double e = std::abs(depth - referenceDepth) / referenceDepth;
    d.depthMean += e;
    d.depthMax = std::max(d.depthMax, e);
  }
  d.rgbMean /= 3.0 * static_cast<double>(frame.pixelCount());
  if (d.bothHit) d.depthMean /= static_cast<double>(d.bothHit);
  return d;
}

double meanSteps(const FrameBuffers& frame) {
  double sum = 0;
  for (float s : frame.aovs[aov::kSteps]) sum += s;
  return sum / static_cast<double>(frame.pixelCount());
}

// The march pass's and the whole frame's device time for each timeline given (frame at t = 0,
// fastest of 5 rounds over all of them): what the march optimisations are measured with. Also
// the mean march steps (DE evaluations per pixel: a load-free measure of the march's work) and
// how far the image is from the seed's plain sphere tracing (render.over_relaxation=1).
int marchTimes(const std::vector<std::string>& args) {
  std::vector<std::string> settings, timelines;
  for (const std::string& arg : args) (arg.ends_with(".yaml") ? timelines : settings).push_back(arg);
  if (timelines.empty()) usage("march [WxH] [KEY=VALUE...] TIMELINE.yaml...");
  const Options options = parseOptions(settings, 1);
  constexpr int kRounds = 5;
  Lab lab;
  std::vector<render::GpuPassSeconds> best(timelines.size());
  std::vector<FrameBuffers> frames(timelines.size());
  for (int round = 0; round < kRounds; ++round)
    for (size_t i = 0; i < timelines.size(); ++i) {
      render::RenderTimings t;
      frames[i] = lab.render(loadPreset(timelines[i], options), &t);
      best[i] = round == 0 ? t.gpu : fastest(best[i], t.gpu);
    }
  for (size_t i = 0; i < timelines.size(); ++i) {
    Preset plain = loadPreset(timelines[i], options);
    plain.frame.march.overRelaxation = 1.0f;
    const FrameBuffers reference = lab.render(plain);
    const FrameDifference d = difference(frames[i], reference);
    std::printf(
        "%-20s %dx%d march %7.1f ms total %7.1f ms | steps %.2f (plain %.2f) | vs plain: masks differ %zu px,"
        " depth rel mean %.1e max %.1e, RGB mean %.1e max %.3f\n",
        fs::path(timelines[i]).stem().c_str(), options.resolution.x, options.resolution.y, best[i].march * 1e3,
        best[i].total() * 1e3, meanSteps(frames[i]), meanSteps(reference), d.maskDiffers, d.depthMean, d.depthMax,
        d.rgbMean, d.rgbMax);
  }
  return 0;
}

int run(const std::vector<std::string>& args) {
  if (args.empty()) usage("expected a command: view, agreement, bench or march");
  if (args[0] == "view") return view(args);
  if (args[0] == "agreement") return measureAgreement(args);
  if (args[0] == "bench") return bench(args);
  if (args[0] == "march") return marchTimes(args);
  usage("unknown command '" + args[0] + "'");
}

}  // namespace
}  // namespace fracaleido

int main(int argc, char** argv) {
  try {
    return fracaleido::run(std::vector<std::string>(argv + 1, argv + argc));
  } catch (const std::exception& error) {
    std::fprintf(stderr, "shading_lab: %s\n", error.what());
    return 1;
  }
}
