#include "render/frame_renderer.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cstring>
#include <limits>
#include <optional>

#include "core/aovs.h"
#include "core/errors.h"
#include "render/ao_pass.h"
#include "render/background.h"
#include "render/fault_injection.h"
#include "render/memory_budget.h"
#include "render/pass_clock.h"
#include "render/passes.h"
#include "render/readback.h"
#include "render/sample_pattern.h"
#include "render/tiles.h"
#include "render/uniforms.h"
#include "shader/codegen.h"

namespace fracaleido::render {
namespace {

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

std::string describeStack(const fractal::OperatorStack& stack) {
  std::string out = "[";
  for (size_t i = 0; i < stack.size(); ++i) out += (i ? ", " : "") + std::string(stack[i]->name);
  return out + "]";
}

// The counts the shaders loop over; the timeline rejects values outside these ranges, so one
// here is a caller's bug.
void checkCounts(const scene::FrameState& frame) {
  const auto check = [](const char* what, int value, int lo, int hi) {
    if (value < lo || value > hi)
      throw InternalError(std::string("FrameRenderer: ") + what + " " + std::to_string(value) + " (" +
                          std::to_string(lo) + ".." + std::to_string(hi) + ")");
  };
  check("samples per pixel", frame.march.samples, 1, FRAC_MAX_SAMPLES);
  // The shaders' loops run at least once (shaders/distance.glsl): the timeline asks for >= 1 too.
  check("fractal iterations", frame.fractal.iterations, 1, 1000);
  check("march max steps", frame.march.maxSteps, 1, 100000);
  check("ao.directions", frame.ao.directions, 1, 32);
  check("ao.steps", frame.ao.steps, 1, 32);
  check("ao.blur_radius", frame.ao.blurRadius, 0, FRAC_MAX_BLUR_RADIUS);
}

}  // namespace

RendererOptions resolvedOptions(const gpu::Context& context, glm::ivec2 resolution, RendererOptions options) {
  if (options.tileSize == 0) options.tileSize = tileSizeFor(context.device());
  options.marchRays = chosenMarchRays(context, resolution, options);
  return options;
}

int chosenMarchRays(const gpu::Context& context, glm::ivec2 resolution, const RendererOptions& options) {
  if (options.marchRays > 0) return options.marchRays;
  const uint64_t plannedPixels = static_cast<uint64_t>(resolution.x) * static_cast<uint64_t>(resolution.y) *
                                 static_cast<uint64_t>(std::max(1, options.plannedFrames));
  return marchRaysFor(context.device(), plannedPixels);
}

struct FrameRenderer::Impl {
  Impl(gpu::Context& c, fractal::OperatorStack s, glm::ivec2 r, RendererOptions o)
      : context(c), stack(std::move(s)), resolution(r), options(o), clock(c) {}

  gpu::Context& context;
  fractal::OperatorStack stack;
  glm::ivec2 resolution;
  RendererOptions options;
  int compiles = 0;
  RenderTimings timings;
  PassClock clock;
  std::optional<InjectedFault> fault = injectedFaultFromEnvironment();  // a test hook; normally none

  int marchRays = chosenMarchRays(context, resolution, options);  // pixels per march invocation
  bool inParts = marchesInParts(marchRays, options.marchInParts, options.tileSize);
  int coneChains = options.coneChains > 0 ? options.coneChains : coneChainsFor(marchRays);
  // `march` is the whole march, or its first part, and then `marchRest` the rest parts (march.comp).
  Pass cone, march, marchRest, surfacePass, shadowPass, shade;
  const shader::ShaderCompiler* surfaceCompiler = nullptr;  // the constructor's, for buildSurfacePass
  int surfaceColoring = -1;                                 // what surfacePass was built for (-1: not yet)
  bool surfaceDeAo = false;
  bool frameShadows = false;  // whether the frame being rendered has a light with shadows (upload)
  bool shadowPassBuilt = false;
  bool frameGlow = false;  // whether it has glow (upload); the march passes were built for `marchGlow`
  bool marchGlow = false;
  const shader::ShaderCompiler* marchCompiler = nullptr;  // the constructor's, for buildMarchPasses
  gpu::Buffer uniforms;
  // The march's hits of the sample (or, where a frame's do not fit one buffer, of the tile)
  // for the surface pass, HBAO and its blur (shaders/hit_list.glsl).
  gpu::Buffer hitList;
  bool hitListCoversFrame = false;
  uint32_t hitGroupsPerRow = options.hitGroupsPerRow > 0 ? options.hitGroupsPerRow
                                                         : context.limits().maxWorkGroupCount[0];
  // The cone pass's blocks of a tile that the march marches (shaders/block_list.glsl).
  gpu::Buffer blockList;
  bool surfaceClearPending = false;  // startSample, recordSampleClears
  // The current sample's stamp of gSurface (shaders/gbuffer.glsl, PassPush.modes.w); 0 before the first.
  int32_t surfaceStamp = 0;
  // The last stamp before they start again at 1: floats hold every integer up to 2^24 exactly.
  int32_t lastSurfaceStamp = options.lastSurfaceStamp > 0 ? options.lastSurfaceStamp : int32_t{1} << 24;
  bool aoClearPending = false;
  // One sample's G-buffer (shaders/gbuffer.glsl) and AO (aoBlurred is the blur's halfway image).
  gpu::Image surface, normal, trap, ao, aoBlurred;
  // Each hit's shadows of lights 0-3 and 4-7, a component each (shaders/shadow.comp).
  gpu::Image shadow, shadowMore;
  // With glow: x the smallest DE each ray of the sample saw (march.comp), +inf where none marched.
  gpu::Image glow;
  bool glowClearPending = false;
  // Where each block's pixels start marching (shaders/march_cone.comp), a texel per block.
  gpu::Image coneStart;
  // The rays the first part of a march in two parts leaves going (march.comp saveRay).
  gpu::Image continuation;
  // What the shade pass accumulates over the samples (shaders/shade.comp); the AOV images
  // (core/aovs.h's numbering, Aov::image) only with options.aovs (without, they stay empty
  // and unbound).
  gpu::Image outColor;
  std::array<gpu::Image, kAovImages> outAovs;
  // One band of rows of every output image, in the order of `outputs`, reused band after band.
  gpu::Buffer staging;
  std::vector<gpu::Image*> outputs;
  int bandRows = 0;
  // Last: they refer to the pipelines and resources above.
  gpu::BindGroup coneBindings, marchBindings, marchRestBindings, surfaceBindings, shadowBindings, shadeBindings;
  std::unique_ptr<AoPass> aoPass;

  Pass buildPass(const shader::ShaderCompiler& compiler, const shader::ShaderSource& source) {
    ++compiles;
    return render::buildPass(context, compiler, source, sizeof(abi::PassPush));
  }

  // The shade pass's group: the G-buffer, AO and outputs (the AOV images by kAovImageNames).
  gpu::BindGroup bindShade() {
    std::vector<NamedResource> resources = {
        {"gSurface", &surface}, {"gNormal", &normal},    {"gTrap", &trap},
        {"aoImage", &ao},       {"gShadow", &shadow},    {"gShadowMore", &shadowMore},
        {"gGlow", &glow},       {"accColor", &outColor}, {"HIT_LIST", &hitList}};
    if (options.aovs)
      for (size_t i = 0; i < kAovImages; ++i) resources.push_back({kAovImageNames[i], &outAovs[i]});
    return bindPass(context, shade, uniforms, resources);
  }

  // The frame block, and the surface pass for the frame's colouring and AO if it has others.
  void upload(const scene::FrameState& frame, std::optional<glm::vec2> lensPoint = {}) {
    abi::FrameUniforms u = packFrameUniforms(frame, lensPoint);
    u.cameraUp.w = options.coneMarch ? 1.0f : 0.0f;
    std::memcpy(uniforms.bytes().data(), &u, sizeof u);
    buildSurfacePass(u.flags.y, u.flags.z == FRAC_AO_DE);
    frameShadows = std::ranges::any_of(frame.lights, [](const scene::LightState& light) { return light.shadows; });
    const bool beyondFour = frame.lights.size() > 4 && std::any_of(frame.lights.begin() + 4, frame.lights.end(),
                                                                   [](const auto& light) { return light.shadows; });
    if ((frameShadows && !options.shadows) || (beyondFour && !options.shadowsBeyondFourLights) ||
        (frame.glow.enabled && !options.glow))
      throw InternalError(
          "FrameRenderer: a frame with shadows or glow for a renderer made without their images "
          "(RendererOptions::shadows, shadowsBeyondFourLights, glow)");
    if (frameShadows) buildShadowPass();
    frameGlow = frame.glow.enabled;
    if (frameGlow != marchGlow) buildMarchPasses(frameGlow);
  }

  // The cone pass and the march (its parts too) for frames with or without glow, which their
  // shaders compile in (glow.enabled is not animatable): built again only when it changes.
  void buildMarchPasses(bool withGlow) {
    const shader::ShaderCompiler& compiler = *marchCompiler;
    Pass newCone = buildPass(compiler, shader::generateMarchConeShader(stack, options.aovs, coneChains, withGlow));
    const gpu::DeviceLimits& limits = context.limits();
    const shader::MarchShaderChoices choices{
        .raysPerInvocation = marchRays,
        .part = inParts ? shader::MarchPart::First : shader::MarchPart::Whole,
        .endRowsEarly = options.endRowsEarly && limits.subgroupArithmetic,
        .subgroupAppends = options.subgroupAppends && limits.subgroupArithmetic && limits.subgroupBallot,
        .stepsAov = options.aovs,
        .glow = withGlow};
    Pass newMarch = buildPass(compiler, shader::generateMarchShader(stack, choices));
    Pass newRest;
    if (inParts) {
      shader::MarchShaderChoices rest = choices;
      rest.part = shader::MarchPart::Rest;
      rest.endRowsEarly = false;
      newRest = buildPass(compiler, shader::generateMarchShader(stack, rest));
    }
    const auto bindMarch = [&](const Pass& pass) {
      std::vector<NamedResource> resources = {
          {"gSurface", &surface}, {"coneImage", &coneStart}, {"HIT_LIST", &hitList}, {"BLOCK_LIST", &blockList}};
      if (inParts) resources.push_back({"continuation", &continuation});
      if (withGlow) resources.push_back({"gGlow", &glow});
      return bindPass(context, pass, uniforms, resources);
    };
    // The old groups before the old pipelines they were made for.
    coneBindings = bindPass(context, newCone, uniforms,
                            {{"coneImage", &coneStart}, {"gSurface", &surface}, {"BLOCK_LIST", &blockList}});
    marchBindings = bindMarch(newMarch);
    if (inParts) marchRestBindings = bindMarch(newRest);
    cone = std::move(newCone);
    march = std::move(newMarch);
    marchRest = std::move(newRest);
    marchGlow = withGlow;
  }

  // The shadow pass, built at the first frame with a shadowed light (a timeline without
  // shadows never compiles it).
  void buildShadowPass() {
    if (shadowPassBuilt) return;
    const int rays = options.shadowRays > 0 ? options.shadowRays : shadowRaysFor(context.device());
    shadowPass = buildPass(*surfaceCompiler, shader::generateShadowShader(stack, rays));
    shadowBindings = bindPass(context, shadowPass, uniforms,
                              {{"gSurface", &surface},
                               {"gNormal", &normal},
                               {"gShadow", &shadow},
                               {"gShadowMore", &shadowMore},
                               {"HIT_LIST", &hitList}});
    shadowPassBuilt = true;
  }

  // The surface pass for the frame's colouring (FRAC_COLORING_*) and AO, which its shader
  // compiles in (shader::generateSurfaceShader): built again only when they change, which in a
  // timeline they do not (neither is animatable); the constructor builds the defaults'.
  void buildSurfacePass(int coloring, bool deAo) {
    if (coloring == surfaceColoring && deAo == surfaceDeAo) return;
    const int chains =
        options.surfaceChains > 0 ? options.surfaceChains : surfaceChainsFor(context.device(), marchRays);
    const shader::ShaderSource source = shader::generateSurfaceShader(stack, chains, coloring, deAo);
    Pass pass = buildPass(*surfaceCompiler, source);
    gpu::BindGroup bindings = bindPass(
        context, pass, uniforms,
        {{"gSurface", &surface}, {"gNormal", &normal}, {"gTrap", &trap}, {"aoImage", &ao}, {"HIT_LIST", &hitList}});
    surfaceBindings = std::move(bindings);  // the old group before the old pipeline it was made for
    surfacePass = std::move(pass);
    surfaceColoring = coloring, surfaceDeAo = deAo;
  }

  // The hit list's header (shaders/hit_list.glsl), from the host: safe between submissions,
  // since every one has returned (Context::submit waits) and made its writes visible here.
  std::array<uint32_t, FRAC_HIT_LIST_HEADER> hitListHeader() const {
    std::array<uint32_t, FRAC_HIT_LIST_HEADER> header{};
    std::memcpy(header.data(), hitList.bytes().data(), sizeof header);
    return header;
  }
  void setHitListHeader(const std::array<uint32_t, FRAC_HIT_LIST_HEADER>& header) {
    std::memcpy(hitList.bytes().data(), header.data(), sizeof header);
  }

  // Before a sample's first tile: no hits yet, the sample's stamp of gSurface (gbuffer.glsl);
  // with HBAO over the list, its first tile clears the AO images.
  void startSample(bool hbaoOn) {
    auto header = hitListHeader();
    header[FRAC_HIT_LIST_COUNT] = 0;
    setHitListHeader(header);
    nextSurfaceStamp();
    aoClearPending = hbaoOn && hitListCoversFrame;
    glowClearPending = frameGlow;
  }

  // A stamp no texel of gSurface holds: one more than the last sample's, or, at the first
  // sample (the image's contents undefined) and once the stamps would leave the floats'
  // exact integers, 1 after a clear.
  void nextSurfaceStamp() {
    if (surfaceStamp > 0 && surfaceStamp < lastSurfaceStamp) {
      ++surfaceStamp;
      return;
    }
    surfaceStamp = 1;
    surfaceClearPending = true;
  }

  // A pass's push constants for `tile` in the current sample.
  abi::PassPush passPush(glm::ivec4 tile, glm::vec4 jitter) const { return {tile, jitter, {0, 0, 0, surfaceStamp}}; }

  // Every gSurface texel a miss with no steps, no stamp: at the first sample and when the stamps
  // start again (nextSurfaceStamp). Before the stamps (step 26 of docs/shading.md) this clear
  // came before every sample: the pixels of the blocks that the cone pass leaves off the
  // march's list keep it (shaders/march_cone.comp listOrShare; writing them there cost more
  // than this clear).
  // Every AO texel a miss's (unoccluded, at the background's depth): HBAO and its blur over
  // the hit list read the misses as neighbours but write only at hits (gbuffer.glsl), and the
  // clear costs less than the march's stores in every SIMD row did.
  void recordSampleClears(gpu::Commands& commands, PassClock* timer) {
    if (surfaceClearPending) {
      surfaceClearPending = false;
      commands.clearImage(surface, glm::vec4(0.0f, std::numeric_limits<float>::infinity(), 0.0f, 0.0f));
      if (timer) timer->lap(commands, &GpuPassSeconds::cone);  // the cone's, which relies on it
    }
    if (glowClearPending) {  // the rays the march does not march (the cone pass keeps them off) see no DE
      glowClearPending = false;
      commands.clearImage(glow, glm::vec4(std::numeric_limits<float>::infinity()));
      if (timer) timer->lap(commands, &GpuPassSeconds::cone);
    }
    if (aoClearPending) {
      aoClearPending = false;
      const glm::vec4 miss(1.0f, std::numeric_limits<float>::infinity(), 0.0f, 0.0f);
      commands.clearImage(ao, miss);
      commands.clearImage(aoBlurred, miss);
      if (timer) timer->lap(commands, &GpuPassSeconds::hbao);  // counted as HBAO's, whose list it completes
    }
  }

  // Before each tile: its surface pass has no workgroups until its hits come (x 0, y 1, z 1),
  // and its hits start after the sample's so far (a list of one tile at a time starts empty).
  void startTile() {
    auto header = hitListHeader();
    if (!hitListCoversFrame) header[FRAC_HIT_LIST_COUNT] = 0;
    header[FRAC_HIT_LIST_GROUPS] = 0, header[FRAC_HIT_LIST_GROUPS + 1] = 1, header[FRAC_HIT_LIST_GROUPS + 2] = 1;
    header[FRAC_HIT_LIST_TILE_START] = header[FRAC_HIT_LIST_COUNT];
    setHitListHeader(header);
    std::array<uint32_t, FRAC_BLOCK_LIST_HEADER> noBlocks{};  // every count 0, every y and z 1
    noBlocks[FRAC_BLOCK_LIST_GROUPS + 1] = noBlocks[FRAC_BLOCK_LIST_GROUPS + 2] = 1;
    for (size_t k = 0; k < FRAC_MARCH_REST_PARTS; ++k)
      noBlocks[FRAC_RAY_LIST_GROUPS(k) + 1] = noBlocks[FRAC_RAY_LIST_GROUPS(k) + 2] = 1;
    std::memcpy(blockList.bytes().data(), noBlocks.data(), sizeof noBlocks);
  }

  void marchTile(const abi::PassPush& push) {
    startTile();
    context.submit("marching tile " + std::to_string(push.tile.x) + "," + std::to_string(push.tile.y),
                   [&](gpu::Commands& commands) {
                     clock.start(commands);
                     recordMarch(commands, push, &clock, options.marchEveryBlock);
                     commands.hostReadBarrier();  // the hit and block counts, read below and by the next startTile
                   });
    clock.collect(timings.gpu);
    std::array<uint32_t, FRAC_BLOCK_LIST_HEADER> header{};
    std::memcpy(header.data(), blockList.bytes().data(), sizeof header);
    timings.marchedBlocks += header[FRAC_BLOCK_LIST_COUNT];
    timings.continuedRays += header[FRAC_RAY_LIST_COUNT(0)];
    timings.lastPartRays += header[FRAC_RAY_LIST_COUNT(FRAC_MARCH_REST_PARTS - 1)];
  }

  // The cone pass, the march it starts, and the surface pass over the march's hits; each timed
  // on `clock` when given one; with `listEveryBlock`, the march marches every block of the tile
  // (RendererOptions::marchEveryBlock). After startTile.
  void recordMarch(gpu::Commands& commands, const abi::PassPush& push, PassClock* timer, bool listEveryBlock) {
    recordSampleClears(commands, timer);
    abi::PassPush conePush = push;
    conePush.modes.x = listEveryBlock ? 1 : 0;
    commands.dispatch(cone.pipeline, coneBindings, coneGroupsFor(push.tile, coneChains), conePush);
    if (timer) timer->lap(commands, &GpuPassSeconds::cone);
    commands.computeBarrier();
    commands.dispatchIndirect(march.pipeline, marchBindings, blockList, FRAC_BLOCK_LIST_GROUPS * sizeof(uint32_t),
                              push);
    if (timer) timer->lap(commands, &GpuPassSeconds::march);
    if (inParts) {
      // Each rest part over the list the part before it filled (push.modes.z: which).
      for (int k = 0; k < FRAC_MARCH_REST_PARTS; ++k) {
        abi::PassPush restPush = push;
        restPush.modes.z = k;
        const auto groupsOffset = static_cast<uint64_t>(FRAC_RAY_LIST_GROUPS(k)) * sizeof(uint32_t);
        commands.computeBarrier();
        commands.dispatchIndirect(marchRest.pipeline, marchRestBindings, blockList, groupsOffset, restPush);
      }
      if (timer) timer->lap(commands, &GpuPassSeconds::marchRest);
    }
    commands.computeBarrier();
    commands.dispatchIndirect(surfacePass.pipeline, surfaceBindings, hitList, FRAC_HIT_LIST_GROUPS * sizeof(uint32_t),
                              push);
    if (timer) timer->lap(commands, &GpuPassSeconds::surface);
    if (frameShadows) {
      commands.computeBarrier();  // the surface pass's normals
      commands.dispatchIndirect(shadowPass.pipeline, shadowBindings, hitList, FRAC_HIT_LIST_GROUPS * sizeof(uint32_t),
                                push);
      if (timer) timer->lap(commands, &GpuPassSeconds::shadow);
    }
  }

  // HBAO and its blur (when the frame asks for them; over the sample's hits where the list
  // holds them all), then shading: over the hits too for one sample without AOVs, else over
  // the whole frame.
  void shadeSample(const scene::FrameState& frame, const abi::PassPush& push) {
    const bool hbaoOn = frame.ao.enabled && frame.ao.mode == scene::AoMode::Hbao;
    const bool blurOn = hbaoOn && frame.ao.blurRadius > 0;
    const gpu::WorkGroups groups = groupsFor(push.tile);
    const std::optional<uint32_t> listedHits =
        hitListCoversFrame ? std::optional<uint32_t>(hitListHeader()[FRAC_HIT_LIST_COUNT]) : std::nullopt;
    // (Glow lights misses too.)
    const bool shadeOverHits = listedHits && !options.aovs && frame.march.samples == 1 && !frame.glow.enabled;
    context.submit("shading sample " + std::to_string(static_cast<int>(push.jitter.z)), [&](gpu::Commands& commands) {
      clock.start(commands);
      commands.computeBarrier();  // the march tiles' G-buffer writes -> the reads below
      if (hbaoOn) {
        aoPass->record(commands, push, blurOn, clock, listedHits);
        commands.computeBarrier();
      }
      if (shadeOverHits) {
        // One sample, colour only: a miss's colour is 0 (premultiplied, no background), so
        // only the hits are shaded, over the list, after a clear.
        commands.clearImage(outColor, glm::vec4(0.0f));
        abi::PassPush listed = push;
        listed.modes.y = 1;
        if (*listedHits > 0)
          commands.dispatch(shade.pipeline, shadeBindings, hitGroupsFor(*listedHits, hitGroupsPerRow), listed);
      } else {
        commands.dispatch(shade.pipeline, shadeBindings, groups, push);
      }
      clock.lap(commands, &GpuPassSeconds::shade);
    });
    clock.collect(timings.gpu);
  }

  void copyBand(int firstRow, int rows) {
    context.submit("copying the frame to host memory", [&](gpu::Commands& commands) {
      clock.start(commands);
      for (size_t i = 0; i < outputs.size(); ++i)
        commands.copyImageRowsToBuffer(*outputs[i], static_cast<uint32_t>(firstRow), static_cast<uint32_t>(rows),
                                       staging, i * bandBytes());
      clock.lap(commands, &GpuPassSeconds::copy);
    });
    clock.collect(timings.gpu);
  }

  size_t bandBytes() const { return staging.size() / outputs.size(); }

  // Output image `i`'s `rows` rows in the staging buffer, as the last copyBand left them.
  std::span<const float> bandTexels(size_t i, int rows) const {
    const auto* first = reinterpret_cast<const float*>(staging.bytes().data() + i * bandBytes());
    return {first, static_cast<size_t>(rows) * static_cast<size_t>(resolution.x) * 4};
  }

  OutputTexels band(int rows) const {
    OutputTexels texels;
    texels.color = bandTexels(0, rows);
    if (!options.aovs) return texels;
    for (size_t i = 0; i < kAovImages; ++i) texels.aovImages[i] = bandTexels(1 + i, rows);
    return texels;
  }

  // Band by band: copy, then unpack into `out` while the staging buffer holds it.
  void readBack(FrameBuffers& out) {
    reserveOutputPlanes(out, options.aovs);
    for (int firstRow = 0; firstRow < resolution.y; firstRow += bandRows) {
      const int rows = std::min(bandRows, resolution.y - firstRow);
      auto start = Clock::now();
      copyBand(firstRow, rows);
      timings.shadeSeconds += secondsSince(start);
      start = Clock::now();
      appendOutputRows(band(rows), out);
      timings.readbackSeconds += secondsSince(start);
    }
  }
};

FrameRenderer::FrameRenderer(gpu::Context& context, const shader::ShaderCompiler& compiler,
                             fractal::OperatorStack stack, glm::ivec2 resolution, RendererOptions options) {
  if (resolution.x < 1 || resolution.y < 1)
    throw InternalError("FrameRenderer: resolution " + std::to_string(resolution.x) + "x" +
                        std::to_string(resolution.y) + " has no pixels");
  if (options.readbackRows < 0) throw InternalError("FrameRenderer: read-back rows must be 0 (automatic) or more");
  if (options.marchRays != 0 && options.marchRays != 2 && options.marchRays != 4 && options.marchRays != 8)
    throw InternalError("FrameRenderer: march rays must be 0 (automatic), 2, 4 or 8");
  if (options.coneChains != 0 && options.coneChains != 2 && options.coneChains != 8)
    throw InternalError("FrameRenderer: cone chains must be 0 (automatic), 2 or 8");
  if (options.surfaceChains != 0 && options.surfaceChains != 2 && options.surfaceChains != 4 &&
      options.surfaceChains != 8)
    throw InternalError("FrameRenderer: surface chains must be 0 (automatic), 2, 4 or 8");
  if (options.shadowRays != 0 && options.shadowRays != 2 && options.shadowRays != 4)
    throw InternalError("FrameRenderer: shadow rays must be 0 (automatic), 2 or 4");
  if (stack.size() > FRAC_MAX_OPERATORS)
    throw InternalError("FrameRenderer: " + std::to_string(stack.size()) + " operators, at most " +
                        std::to_string(FRAC_MAX_OPERATORS));
  if (options.tileSize < 0) throw InternalError("FrameRenderer: tile size must be 0 (automatic) or at least 1");
  options = resolvedOptions(context, resolution, options);  // what render::frameMemory counts
  if (largestTileGroups(resolution, options.tileSize) > kLeastMaxWorkGroups)
    throw InternalError("FrameRenderer: tiles of " + std::to_string(options.tileSize) +
                        " pixels a side need more than " + std::to_string(kLeastMaxWorkGroups) +
                        " workgroups in one indirect dispatch (render::largestTileGroups)");

  const auto width = static_cast<uint32_t>(resolution.x), height = static_cast<uint32_t>(resolution.y);
  impl_ = std::make_unique<Impl>(context, std::move(stack), resolution, options);
  Impl& r = *impl_;
  r.outputs = {&r.outColor};
  if (options.aovs)
    for (gpu::Image& image : r.outAovs) r.outputs.push_back(&image);

  // Memory first, pipelines after: on a CPU device the context faults the new memory in on a
  // thread of its own (gpu/prefault.h) while this one compiles the shaders.
  // render/memory_budget.cpp counts these allocations (checked before this constructor runs).
  if (r.fault && !r.fault->frame) context.injectFault(r.fault->fault);
  const FrameMemory memory = frameMemory(resolution, options, context.limits().maxStorageBufferBytes);
  r.hitListCoversFrame = memory.hitListCoversFrame;
  r.uniforms = context.createBuffer(sizeof(abi::FrameUniforms), gpu::BufferUsage::UniformAndStorage);
  r.hitList = context.createBuffer(memory.hitListBytes, gpu::BufferUsage::StorageAndIndirect);
  r.blockList = context.createBuffer(memory.blockListBytes, gpu::BufferUsage::StorageAndIndirect);
  for (gpu::Image* image : {&r.surface, &r.trap}) *image = context.createImage(width, height);
  // What only some frames need, or a texel to bind in its place (RendererOptions::shadows, glow).
  const auto imageIf = [&](bool needed, gpu::ImagePrecision precision) {
    return needed ? context.createImage(width, height, precision) : context.createImage(1, 1, precision);
  };
  r.glow = imageIf(options.glow, gpu::ImagePrecision::Float32);
  // Half floats where they are plenty: the unit normal (within 2.5e-4 a component, and EXR
  // keeps normals as half anyway); AO, depth and an octahedral normal for the blur and shade.
  // Each plane fewer is fresh memory a CPU device need not fault in (docs/performance.md).
  for (gpu::Image* image : {&r.normal, &r.ao, &r.aoBlurred})
    *image = context.createImage(width, height, gpu::ImagePrecision::Float16);
  r.shadow = imageIf(options.shadows, gpu::ImagePrecision::Float16);
  r.shadowMore = imageIf(options.shadowsBeyondFourLights, gpu::ImagePrecision::Float16);
  for (gpu::Image* output : r.outputs) *output = context.createImage(width, height);
  const glm::ivec2 blocks = coneBlocks(resolution);
  r.coneStart = context.createImage(static_cast<uint32_t>(blocks.x), static_cast<uint32_t>(blocks.y));
  if (r.inParts) {
    const glm::ivec2 continuation = continuationSize(resolution, options.tileSize);
    r.continuation = context.createImage(static_cast<uint32_t>(continuation.x), static_cast<uint32_t>(continuation.y));
  }
  r.bandRows = memory.bandRows;
  r.staging = context.createBuffer(memory.stagingBytes, gpu::BufferUsage::Readback);

  r.marchCompiler = &compiler;
  r.buildMarchPasses(false);  // the defaults' (scene::FrameState: no glow)
  r.surfaceCompiler = &compiler;
  r.buildSurfacePass(FRAC_COLORING_ORBIT_TRAP, false);  // the defaults' (scene::FrameState)
  r.shade = r.buildPass(compiler, shader::generateShadeShader(options.aovs));

  r.shadeBindings = r.bindShade();
  r.aoPass = std::make_unique<AoPass>(context, compiler, r.uniforms, r.surface, r.normal, r.ao, r.aoBlurred, r.hitList,
                                      r.hitGroupsPerRow);
  r.compiles += AoPass::kShaders;
}

FrameRenderer::~FrameRenderer() = default;
FrameRenderer::FrameRenderer(FrameRenderer&&) noexcept = default;
FrameRenderer& FrameRenderer::operator=(FrameRenderer&&) noexcept = default;

FrameBuffers FrameRenderer::render(const scene::FrameState& frame, std::span<const scene::FrameState> atSamples) {
  Impl& r = *impl_;
  if (frame.resolution != r.resolution)
    throw InternalError("FrameRenderer for " + std::to_string(r.resolution.x) + "x" + std::to_string(r.resolution.y) +
                        " was given a " + std::to_string(frame.resolution.x) + "x" +
                        std::to_string(frame.resolution.y) + " frame");
  if (const auto frameStack = operatorStack(frame.fractal); frameStack != r.stack)
    throw InternalError("FrameRenderer for the operator stack " + describeStack(r.stack) + " was given a frame with " +
                        describeStack(frameStack));
  checkCounts(frame);
  const int samples = frame.march.samples;
  if (!atSamples.empty() && atSamples.size() != static_cast<size_t>(samples))
    throw InternalError("FrameRenderer: " + std::to_string(atSamples.size()) + " sample states for a frame of " +
                        std::to_string(samples) + " samples");
  for (const scene::FrameState& state : atSamples)
    if (state.resolution != r.resolution || operatorStack(state.fractal) != r.stack || state.march.samples != samples)
      throw InternalError("FrameRenderer: a sample's state differs from its frame in resolution, operators or samples");
  if (r.fault && r.fault->frame == frame.frame) r.context.injectFault(r.fault->fault);
  // A frame whose samples differ (a lens, a shutter) uploads each sample's numbers before it;
  // any other uploads its frame's once, as it always has.
  const bool lens = frame.camera.aperture > 0 ||
                    std::ranges::any_of(atSamples, [](const scene::FrameState& s) { return s.camera.aperture > 0; });
  const bool perSample = lens || !atSamples.empty();
  const std::vector<glm::vec2> lensPoints = lens ? lensPositions(samples) : std::vector<glm::vec2>{};
  const auto sampleState = [&](int s) -> const scene::FrameState& {
    return atSamples.empty() ? frame : atSamples[static_cast<size_t>(s)];
  };
  const auto uploadSample = [&](int s) {
    r.upload(sampleState(s), lens ? std::optional(lensPoints[static_cast<size_t>(s)]) : std::nullopt);
  };
  if (!perSample) r.upload(frame);

  r.timings = RenderTimings{};
  r.timings.samples = samples;
  const std::vector<glm::ivec4> tiles = splitIntoTiles(r.resolution, r.options.tileSize);
  r.timings.tiles = static_cast<int>(tiles.size());
  const glm::ivec4 whole(0, 0, r.resolution.x, r.resolution.y);
  const std::vector<glm::vec2> positions = samplePositions(samples);
  for (int s = 0; s < samples; ++s) {
    const glm::vec4 jitter(positions[static_cast<size_t>(s)], static_cast<float>(s), static_cast<float>(samples));
    auto start = Clock::now();
    if (perSample) uploadSample(s);
    r.startSample(frame.ao.enabled && frame.ao.mode == scene::AoMode::Hbao);
    for (const glm::ivec4& tile : tiles) r.marchTile(r.passPush(tile, jitter));
    r.timings.marchSeconds += secondsSince(start);
    start = Clock::now();
    r.shadeSample(frame, r.passPush(whole, jitter));
    r.timings.shadeSeconds += secondsSince(start);
  }
  FrameBuffers out;
  out.width = r.resolution.x;
  out.height = r.resolution.y;
  r.readBack(out);
  // A uniform background needs no plane (100 MB at 4K): the sinks composite over its colour.
  if (frame.backgroundBottom) {
    const auto start = Clock::now();
    out.background = backgroundPlane(frame);
    r.timings.readbackSeconds += secondsSince(start);
  }
  return out;
}

void FrameRenderer::warmUp(const scene::FrameState& like) {
  Impl& r = *impl_;
  scene::FrameState frame;
  frame.resolution = r.resolution;
  frame.coloring.mode = like.coloring.mode;
  frame.ao = like.ao;
  frame.lights = like.lights;
  frame.glow.enabled = like.glow.enabled;
  for (const fractal::OperatorDescriptor* op : r.stack) frame.fractal.operators.push_back(fractal::makeOperator(*op));
  r.upload(frame);
  r.startSample(true);
  const abi::PassPush pixel = r.passPush({0, 0, 1, 1}, {0.5f, 0.5f, 0, 1});
  r.startTile();
  r.context.submit("warming up the shaders", [&](gpu::Commands& commands) {
    r.clock.start(commands);
    r.recordMarch(commands, pixel, nullptr, true);  // the march runs whether or not the pixel has a step
    commands.computeBarrier();
    r.aoPass->record(commands, pixel, true, r.clock, std::nullopt);  // the same machine code either way
    commands.computeBarrier();
    commands.dispatch(r.shade.pipeline, r.shadeBindings, groupsFor(pixel.tile), pixel);
  });
  GpuPassSeconds ignored;
  r.clock.collect(ignored);
}

int FrameRenderer::shaderCompiles() const { return impl_->compiles; }
const RenderTimings& FrameRenderer::lastTimings() const { return impl_->timings; }
glm::ivec2 FrameRenderer::resolution() const { return impl_->resolution; }
const fractal::OperatorStack& FrameRenderer::stack() const { return impl_->stack; }

}  // namespace fracaleido::render
