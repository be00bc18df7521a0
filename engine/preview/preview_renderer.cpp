#include "preview/preview_renderer.h"

#include <chrono>

#include "gpu/context.h"
#include "job/color_setup.h"
#include "job/render_session.h"
#include "output/display_frame.h"
#include "shader/compiler.h"

namespace fracaleido::preview {

struct PreviewRenderer::Device {
  gpu::Context context;
  shader::ShaderCompiler compiler;
  std::optional<fractal::OperatorStack> stack;
  render::RendererOptions options;
  std::map<std::pair<int, int>, render::FrameRenderer> renderers;
  // The colour setup of the last timeline (its OCIO processors), kept while its hash holds.
  std::string colorsFor;
  std::optional<job::ColorSetup> colors;

  explicit Device(const job::DeviceChoice& choice) : context(gpu::ContextOptions{choice.device, choice.validation}) {}
};

PreviewRenderer::PreviewRenderer(const job::DeviceChoice& device) : device_(std::make_unique<Device>(device)) {}
PreviewRenderer::~PreviewRenderer() = default;

PreviewImage PreviewRenderer::render(const timeline::Timeline& timeline, double timeSeconds, glm::ivec2 size,
                                     int samples) {
  Device& d = *device_;
  PreviewImage image;
  const fractal::OperatorStack stack = timeline::operatorStack(timeline);
  const render::RendererOptions options = job::imageNeeds(timeline, render::RendererOptions{.aovs = false});
  if (!d.stack || !(*d.stack == stack) || d.options.shadows != options.shadows ||
      d.options.shadowsBeyondFourLights != options.shadowsBeyondFourLights || d.options.glow != options.glow) {
    d.renderers.clear();  // the old images go before new ones are made
    d.stack = stack;
    d.options = options;
    image.compiled = true;
  }
  scene::FrameState state = timeline::evaluate(timeline, timeSeconds);
  state.resolution = size;
  state.march.samples = samples;
  const auto key = std::make_pair(size.x, size.y);
  auto found = d.renderers.find(key);
  if (found == d.renderers.end()) {
    found = d.renderers.emplace(key, render::FrameRenderer(d.context, d.compiler, stack, size, options)).first;
    found->second.warmUp(state);
  }
  if (d.colorsFor != timeline.contentHash || !d.colors) {
    d.colors.emplace(job::ColorRequest{}, &timeline, job::OutputKind::Image);
    d.colorsFor = timeline.contentHash;
  }
  const auto start = std::chrono::steady_clock::now();
  FrameBuffers frame = found->second.render(state);
  image.renderSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  d.colors->toWorkingSpace(frame);
  const output::DisplayFrame display = output::toDisplayFrame(frame, d.colors->toWorkingSpace(state.background),
                                                              d.colors->displayTransform(state.exposure));
  output::DisplayCodes codes = output::quantiseDisplayFrame(display, 8);
  image.width = codes.width;
  image.height = codes.height;
  image.rgb = std::move(codes.bytes);
  return image;
}

}  // namespace fracaleido::preview
