#pragma once
// One frame on the GPU. For each anti-aliasing sample: cone -> march (G-buffer) -> surface
// (normals, trap values, DE-based AO) -> shadows (for frames with a shadowed light), tile by
// tile; then HBAO -> cross-bilateral blur, horizontal then vertical -> shade (Phong,
// accumulated over the samples); then the read-back into FrameBuffers, a band of rows at a time. Each pass is its
// own compute pipeline and nothing returns to the host between passes. The operator stack and the resolution are
// fixed per renderer: the shaders are compiled and the images allocated once, in the
// constructor; every number of a FrameState (operator parameters, AO mode, sample count
// included) goes through the uniform buffer and push constants, so a new frame never recompiles.
#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include <glm/vec2.hpp>

#include "core/frame_buffers.h"
#include "fractal/operator.h"
#include "gpu/context.h"
#include "scene/frame_state.h"
#include "shader/compiler.h"

namespace fracaleido::render {

struct RendererOptions {
  // Edge of the march pass's square tiles, in pixels; 0 chooses by device
  // (render::tileSizeFor: 1024 on a CPU device, 512 on a GPU). Each tile is its own submission,
  // so a huge frame is many bounded pieces of work and never one dispatch that holds the queue
  // for minutes. Smaller tiles cost more on a CPU device: each tile's eight or more dispatches
  // (cone, march and its parts, surface) pay lavapipe's start and end of a dispatch
  // (docs/performance.md, "Device choices").
  int tileSize = 0;
  // Rows of the frame per read-back band. The output images reach host memory through one
  // staging buffer, a band of rows at a time, each band unpacked into FrameBuffers before the
  // next is copied: a full-frame copy of every output would be 0.80 GB more at 4K. 0: as many
  // rows as fit render/memory_budget.h's kStagingBudgetBytes (32 MiB). Tests force a few rows.
  int readbackRows = 0;
  // Whether render() fills the AOV planes of FrameBuffers (one per row of core/aovs.h's table)
  // besides rgba and background. Only EXR writes them; without them the shade pass has no AOV
  // output images to allocate, write or copy back (kAovImages: 0.66 GB less on the device at
  // 4K) and those planes stay empty. The colour is the same either way, bit for bit.
  bool aovs = true;
  // Whether each march tile starts with the cone pass (shaders/march_cone.comp): one cone per
  // 4x4 block of pixels marches the stretch of ray the block shares, and the pixels march on
  // from where it hands over. It saves most of the steps of rays that pass near the fractal
  // and miss it; a hit lands elsewhere within its hit threshold (docs/shading.md, "Performance
  // of the march", has the tolerance). Off: every pixel marches from where its ray enters the
  // bounding sphere, as the CPU reference march does (the tests that compare with it).
  bool coneMarch = true;
  // Pixels per march invocation, 2, 4 or 8; 0 chooses by device and plannedFrames
  // (render::marchRaysFor). The pixels are the same either way; tests render both.
  int marchRays = 0;
  // How many frames this renderer is expected to render (a sequence's frame count): only
  // for that choice.
  int plannedFrames = 1;
  // Cones (DE chains) per invocation of the cone pass, 2 or 8; 0 chooses by device
  // (render::coneChainsFor). The pixels are the same either way; tests render both.
  int coneChains = 0;
  // DE chains of the surface pass's normals, 2, 4 or 8; 0 chooses by device
  // (render::surfaceChainsFor). The pixels are the same either way; tests render both.
  int surfaceChains = 0;
  // Hits per invocation of the shadow pass, whose rays towards a light march together as that
  // many DE chains, 2 or 4; 0 chooses by device (render::shadowRaysFor). The pixels are the
  // same either way; tests render both.
  int shadowRays = 0;
  // The images only some frames need, allocated (and counted by render::frameMemory) only where
  // the frames to be rendered use them: each hit's shadows (`shadows`: a light with shadows;
  // `shadowsBeyondFourLights`: one of lights 4-7 with shadows) and each ray's closest approach
  // (`glow`). Without, a 1x1 image stands in (bound, never read), and a frame that needs one
  // is an InternalError. All on by default: a renderer that renders any frame. The sessions set
  // them from the timeline (neither flag is animatable): job::imageNeeds.
  bool shadows = true;
  bool shadowsBeyondFourLights = true;
  bool glow = true;
  // Bytes the hit list may take to hold a whole sample's hits (shaders/hit_list.glsl); 0:
  // render::kHitListBudgetBytes. Beyond, it holds a tile's at a time and HBAO and its blur run
  // over every pixel: the same image. Tests force that with a small budget.
  uint64_t hitListBudgetBytes = 0;
  // Whether the march marches every block of the cone pass, not only those with a ray that
  // takes a step (shaders/block_list.glsl): the same image, more work. For the tests that
  // show it is the same.
  bool marchEveryBlock = false;
  // Workgroups per row of the passes over the hit list (render::hitGroupsFor); 0: the device's
  // limit in x. Tests force a few to render a large list's rows of workgroups at a small size.
  uint32_t hitGroupsPerRow = 0;
  // With eight rays per invocation, whether the march comes in parts: the first stops after
  // FRAC_MARCH_FIRST_ROUNDS rounds of turns (or earlier: endRowsEarly) and the rays still
  // going are marched on packed, 64 to a SIMD row, in FRAC_MARCH_REST_PARTS parts of
  // FRAC_MARCH_REST_TURNS turns but the last (shaders/march.comp; render::marchesInParts). The
  // same image, less time on a CPU device; off for the tests that show it is the same.
  bool marchInParts = true;
  // In a march in parts, whether a SIMD row may end its first part early, once few of its rays
  // still go (up to FRAC_MARCH_FIRST_ROUNDS_EARLY rounds; shaders/march.comp fewStillGo), where
  // the device has subgroup arithmetic (gpu::DeviceLimits::subgroupArithmetic). The same
  // image; off for the tests that show it is the same.
  bool endRowsEarly = true;
  // Whether a SIMD row of the march takes its slots on the hit list and the lists of rays going
  // on with one atomic, where the device has subgroup arithmetic and ballots
  // (gpu::DeviceLimits; shaders/march.comp reserveHits), not one an invocation. The same image;
  // off for the tests that show it is the same.
  bool subgroupAppends = true;
  // The last stamp of gSurface before the stamps start again at 1 with a clear
  // (shaders/gbuffer.glsl); 0: 2^24, the floats' last exact integer. Tests force a few.
  int32_t lastSurfaceStamp = 0;
};

// Device time of each pass of the last render() from GPU timestamps (lavapipe: 1 ns ticks),
// summed over tiles and anti-aliasing samples. All 0 on a device without timestamps.
struct GpuPassSeconds {
  double cone = 0;       // the cone pass before each march tile (shaders/march_cone.comp)
  double march = 0;      // the march tiles; a march in parts: its first part
  double marchRest = 0;  // the parts after the first of a march in parts (render::marchesInParts)
  double surface = 0;    // the surface pass after each tile's march: normals, trap values, DE-based AO at its hits
  double shadow = 0;     // the shadow pass after it, for frames with a shadowed light (shaders/shadow.comp)
  double hbao = 0;
  double blur = 0;  // both axes
  double shade = 0;
  double copy = 0;  // the output images into the host-visible staging buffer, all bands
  double total() const { return cone + march + marchRest + surface + shadow + hbao + blur + shade + copy; }
};

// Seconds of the last render(), for progress output and benchmarks.
struct RenderTimings {
  double marchSeconds = 0;     // wall clock: all march tiles
  double shadeSeconds = 0;     // wall clock: AO, blur and shade passes and the copies to host memory
  double readbackSeconds = 0;  // wall clock: the staging buffer -> FrameBuffers, all bands
  GpuPassSeconds gpu;          // device time per pass
  int tiles = 0;               // march submissions per sample
  int samples = 0;
  int64_t marchedBlocks = 0;  // cone blocks the march marched, all tiles and samples (block_list.glsl)
  int64_t continuedRays = 0;  // rays a march in parts marched on after its first, all tiles and samples
  int64_t lastPartRays = 0;   // of those, the rays still going at the last part (FRAC_MARCH_REST_PARTS)
};

// The options' rays per march invocation, or render::marchRaysFor's choice for the device and
// the pixels a renderer with these options plans to march: what FrameRenderer takes.
int chosenMarchRays(const gpu::Context& context, glm::ivec2 resolution, const RendererOptions& options);
// The options with every automatic choice the memory depends on made for the device (the
// march's rays, the tile size): what FrameRenderer allocates for, what render::frameMemory counts.
RendererOptions resolvedOptions(const gpu::Context& context, glm::ivec2 resolution, RendererOptions options);

class FrameRenderer {
 public:
  // `context` and `compiler` must outlive the renderer. Compiles march.comp for `stack` and
  // shade.comp (through the compiler's SPIR-V cache) and allocates the images.
  FrameRenderer(gpu::Context& context, const shader::ShaderCompiler& compiler, fractal::OperatorStack stack,
                glm::ivec2 resolution, RendererOptions options = {});
  ~FrameRenderer();
  FrameRenderer(FrameRenderer&&) noexcept;
  FrameRenderer& operator=(FrameRenderer&&) noexcept;

  // `frame` must have this renderer's resolution and operator kinds in this order, 1..64
  // samples, 1..32 AO directions and steps and a blur radius of 0..16 (InternalError
  // otherwise). Blocks until the frame is in host memory.
  //
  // `atSamples`: for motion blur, the state at each sample's time (as many as frame.march.samples,
  // with the frame's resolution, operator kinds and sample count), each sample rendered with its
  // own; empty, every sample renders `frame`. The rest of what a frame is (its background plane,
  // which passes and images it needs) comes from `frame`. With camera.aperture > 0 each sample
  // looks through its point of the lens (render::lensPositions, scene::throughLens).
  FrameBuffers render(const scene::FrameState& frame, std::span<const scene::FrameState> atSamples = {});

  // Runs each pipeline once on one pixel: lavapipe compiles a shader to machine code at its
  // first dispatch (0.1-0.2 s each), so call this before timing frames. Optional. The surface
  // pass is built for `like`'s colouring and AO (what a timeline's frames all have: neither is
  // animatable; shader::generateSurfaceShader); its other values do not matter.
  void warmUp(const scene::FrameState& like = {});

  // How many shaders this renderer has compiled (or loaded from the SPIR-V cache): those of the
  // constructor, and the surface pass again for a frame whose colouring or AO mode differs from
  // the last (buildSurfacePass). Timing-free evidence that frames do not recompile.
  int shaderCompiles() const;
  const RenderTimings& lastTimings() const;
  glm::ivec2 resolution() const;
  const fractal::OperatorStack& stack() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace fracaleido::render
