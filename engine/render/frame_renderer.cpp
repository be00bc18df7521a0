#include "render/frame_renderer.h"

#include <chrono>
#include <cstring>

#include "core/errors.h"
#include "render/tiles.h"
#include "render/uniforms.h"
#include "shader/codegen.h"

namespace fracaleido::render {
namespace {

using Clock = std::chrono::steady_clock;
using gpu::BindingKind;

double secondsSince(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

// Workgroups covering a tile of w x h pixels (the shaders skip invocations outside it).
gpu::WorkGroups groupsFor(glm::ivec4 tile) {
  const auto cover = [](int pixels) { return static_cast<uint32_t>((pixels + FRAC_WORKGROUP_SIZE - 1) / FRAC_WORKGROUP_SIZE); };
  return {cover(tile.z), cover(tile.w), 1};
}

std::string describeStack(const std::vector<fractal::OperatorKind>& stack) {
  std::string out = "[";
  for (size_t i = 0; i < stack.size(); ++i) out += (i ? ", " : "") + std::string(fractal::operatorName(stack[i]));
  return out + "]";
}

fractal::Operator defaultOperator(fractal::OperatorKind kind) {
  switch (kind) {
    case fractal::OperatorKind::PlaneFold: return fractal::PlaneFold{};
    case fractal::OperatorKind::Rotation: return fractal::Rotation{};
    case fractal::OperatorKind::BoxFold: return fractal::BoxFold{};
    case fractal::OperatorKind::SphereFold: return fractal::SphereFold{};
  }
  throw InternalError("unknown operator kind");
}

}  // namespace

struct FrameRenderer::Impl {
  Impl(gpu::Context& c, std::vector<fractal::OperatorKind> s, glm::ivec2 r, RendererOptions o)
      : context(c), stack(std::move(s)), resolution(r), options(o) {}

  gpu::Context& context;
  std::vector<fractal::OperatorKind> stack;
  glm::ivec2 resolution;
  RendererOptions options;
  int compiles = 0;
  RenderTimings timings;

  gpu::Pipeline march, shade;
  gpu::Buffer uniforms;
  // The G-buffer (march.comp's bindings 1-3) and the shaded colour; they stay on the GPU.
  gpu::Image surface, normal, albedo, color;
  gpu::Buffer surfaceReadback, normalReadback, colorReadback;
  // Last: they refer to the pipelines and resources above.
  gpu::BindGroup marchBindings, shadeBindings;

  gpu::Pipeline buildPipeline(const shader::ShaderCompiler& compiler, const shader::ShaderSource& source,
                              std::vector<BindingKind> bindings) {
    const shader::CompiledShader compiled = compiler.compile(source);
    ++compiles;
    return context.createPipeline({source.name, compiled.spirv, std::move(bindings), sizeof(abi::TilePush)});
  }

  void upload(const scene::FrameState& frame) {
    const abi::FrameUniforms u = packFrameUniforms(frame);
    std::memcpy(uniforms.bytes().data(), &u, sizeof u);
  }

  void marchTile(glm::ivec4 tile) {
    context.submit("marching tile " + std::to_string(tile.x) + "," + std::to_string(tile.y),
                   [&](gpu::Commands& commands) {
                     commands.dispatch(march, marchBindings, groupsFor(tile), abi::TilePush{tile});
                   });
  }
};

FrameRenderer::FrameRenderer(gpu::Context& context, const shader::ShaderCompiler& compiler,
                             std::vector<fractal::OperatorKind> stack, glm::ivec2 resolution, RendererOptions options) {
  if (resolution.x < 1 || resolution.y < 1)
    throw InternalError("FrameRenderer: resolution " + std::to_string(resolution.x) + "x" +
                        std::to_string(resolution.y) + " has no pixels");
  if (options.tileSize < 1) throw InternalError("FrameRenderer: tile size must be at least 1");
  if (stack.size() > FRAC_MAX_OPERATORS)
    throw InternalError("FrameRenderer: " + std::to_string(stack.size()) + " operators, at most " +
                        std::to_string(FRAC_MAX_OPERATORS));

  const auto width = static_cast<uint32_t>(resolution.x), height = static_cast<uint32_t>(resolution.y);
  impl_ = std::make_unique<Impl>(context, std::move(stack), resolution, options);
  Impl& r = *impl_;
  r.march = r.buildPipeline(compiler, shader::generateMarchShader(r.stack),
                            {BindingKind::UniformBuffer, BindingKind::StorageImage, BindingKind::StorageImage,
                             BindingKind::StorageImage});
  r.shade = r.buildPipeline(compiler, shader::generateShadeShader(),
                            {BindingKind::UniformBuffer, BindingKind::StorageImage, BindingKind::StorageImage,
                             BindingKind::StorageImage, BindingKind::StorageImage});
  r.uniforms = context.createBuffer(sizeof(abi::FrameUniforms), gpu::BufferUsage::Uniform);
  r.surface = context.createImage(width, height);
  r.normal = context.createImage(width, height);
  r.albedo = context.createImage(width, height);
  r.color = context.createImage(width, height);
  r.surfaceReadback = context.createBuffer(r.surface.byteSize(), gpu::BufferUsage::Readback);
  r.normalReadback = context.createBuffer(r.normal.byteSize(), gpu::BufferUsage::Readback);
  r.colorReadback = context.createBuffer(r.color.byteSize(), gpu::BufferUsage::Readback);
  const gpu::Resource marchResources[] = {&r.uniforms, &r.surface, &r.normal, &r.albedo};
  r.marchBindings = context.createBindGroup(r.march, marchResources);
  const gpu::Resource shadeResources[] = {&r.uniforms, &r.surface, &r.normal, &r.albedo, &r.color};
  r.shadeBindings = context.createBindGroup(r.shade, shadeResources);
}

FrameRenderer::~FrameRenderer() = default;
FrameRenderer::FrameRenderer(FrameRenderer&&) noexcept = default;
FrameRenderer& FrameRenderer::operator=(FrameRenderer&&) noexcept = default;

FrameBuffers FrameRenderer::render(const scene::FrameState& frame) {
  Impl& r = *impl_;
  if (frame.resolution != r.resolution)
    throw InternalError("FrameRenderer for " + std::to_string(r.resolution.x) + "x" + std::to_string(r.resolution.y) +
                        " was given a " + std::to_string(frame.resolution.x) + "x" +
                        std::to_string(frame.resolution.y) + " frame");
  if (const auto frameStack = operatorStack(frame.fractal); frameStack != r.stack)
    throw InternalError("FrameRenderer for the operator stack " + describeStack(r.stack) + " was given a frame with " +
                        describeStack(frameStack));
  r.upload(frame);

  RenderTimings timings;
  auto start = Clock::now();
  const std::vector<glm::ivec4> tiles = splitIntoTiles(r.resolution, r.options.tileSize);
  for (const glm::ivec4& tile : tiles) r.marchTile(tile);
  timings.tiles = static_cast<int>(tiles.size());
  timings.marchSeconds = secondsSince(start);

  // Shading is a few dozen operations per pixel: one dispatch for the whole frame is bounded.
  start = Clock::now();
  const glm::ivec4 whole(0, 0, r.resolution.x, r.resolution.y);
  r.context.submit("shading the frame", [&](gpu::Commands& commands) {
    commands.computeBarrier();  // the march tiles' G-buffer writes -> shade's reads
    commands.dispatch(r.shade, r.shadeBindings, groupsFor(whole), abi::TilePush{whole});
    commands.copyImageToBuffer(r.surface, r.surfaceReadback);
    commands.copyImageToBuffer(r.normal, r.normalReadback);
    commands.copyImageToBuffer(r.color, r.colorReadback);
  });
  timings.shadeSeconds = secondsSince(start);

  start = Clock::now();
  FrameBuffers out;
  out.width = r.resolution.x;
  out.height = r.resolution.y;
  const size_t pixels = out.pixelCount();
  out.rgba.resize(4 * pixels);
  std::memcpy(out.rgba.data(), r.colorReadback.bytes().data(), out.rgba.size() * sizeof(float));
  // The readback buffers hold tightly packed rgba32f texels, written by the copy.
  const auto* surface = reinterpret_cast<const float*>(r.surfaceReadback.bytes().data());
  const auto* normal = reinterpret_cast<const float*>(r.normalReadback.bytes().data());
  out.depth.resize(pixels);
  out.steps.resize(pixels);
  out.normal.resize(3 * pixels);
  for (size_t i = 0; i < pixels; ++i) {
    out.depth[i] = surface[4 * i + 1];
    out.steps[i] = surface[4 * i + 2];
    for (size_t c = 0; c < 3; ++c) out.normal[3 * i + c] = normal[4 * i + c];
  }
  timings.readbackSeconds = secondsSince(start);
  r.timings = timings;
  return out;
}

void FrameRenderer::warmUp() {
  Impl& r = *impl_;
  scene::FrameState frame;
  frame.resolution = r.resolution;
  for (fractal::OperatorKind kind : r.stack) frame.fractal.operators.push_back(defaultOperator(kind));
  r.upload(frame);
  const glm::ivec4 pixel(0, 0, 1, 1);
  r.context.submit("warming up the shaders", [&](gpu::Commands& commands) {
    commands.dispatch(r.march, r.marchBindings, groupsFor(pixel), abi::TilePush{pixel});
    commands.computeBarrier();
    commands.dispatch(r.shade, r.shadeBindings, groupsFor(pixel), abi::TilePush{pixel});
  });
}

int FrameRenderer::shaderCompiles() const { return impl_->compiles; }
const RenderTimings& FrameRenderer::lastTimings() const { return impl_->timings; }
glm::ivec2 FrameRenderer::resolution() const { return impl_->resolution; }
const std::vector<fractal::OperatorKind>& FrameRenderer::stack() const { return impl_->stack; }

}  // namespace fracaleido::render
