#pragma once
// What every pass of engine/render builds its pipeline and dispatches with (internal).
#include <string_view>
#include <vector>

#include <glm/vec4.hpp>

#include "gpu/context.h"
#include "shader/codegen.h"
#include "shader/compiler.h"

namespace fracaleido::render {

// The march's tile edge (RendererOptions::tileSize) for a device: FRAC_CONTINUATION_PITCH (1024,
// the largest a march in parts takes) on a CPU device, where every tile's dispatches pay
// lavapipe's start and end of a dispatch and no watchdog limits a submission; 512 on a GPU,
// whose driver may reset a submission that runs for seconds.
int tileSizeFor(const gpu::DeviceInfo& device);
// Workgroups covering a tile (x, y, w, h) in pixels; the shaders skip invocations outside it.
gpu::WorkGroups groupsFor(glm::ivec4 tile);
// How many pixels each march.comp invocation marches, their DEs in one loop as independent
// chains (shaders/distance.glsl). On a CPU device 8, in parts (marchesInParts), where the
// renderer has at least kEightRayPixels pixels to march: a core fills the waits of one chain
// with the others' work, but LLVM compiles the larger shaders anew in every process (lavapipe
// caches NIR only), which a single 1280x720 still does not win back. 2 otherwise, and always on
// a GPU, which hides latency with other warps, where each chain costs registers. (4, one march,
// is there for tests and benchmarks.) The figures behind the choice: docs/performance.md,
// "Device choices". `plannedPixels`: the frame's pixels times the frames this renderer is to
// render.
inline constexpr uint64_t kEightRayPixels = uint64_t{2} << 20;  // where the saving repays the compile
int marchRaysFor(const gpu::DeviceInfo& device, uint64_t plannedPixels);
// The DE chains of the surface pass's normals (surface.comp) on a CPU device, whose cores wait
// on each result of a chain: 8 (four hits an invocation, their 24 taps in eights) where the
// march takes eight rays (`marchRays`, marchRaysFor: enough work planned to repay compiling the
// larger shaders), else 4 (two hits' twelve taps in fours); 2 on a GPU, which hides that
// latency with other warps and pays for each chain in registers.
int surfaceChainsFor(const gpu::DeviceInfo& device, int marchRays);
// The hits whose shadow rays each shadow.comp invocation marches together: 4 on a CPU device
// (four DE chains), 2 on a GPU (two, as the march's rays).
int shadowRaysFor(const gpu::DeviceInfo& device);
// The cones each march_cone.comp invocation marches, as that many DE chains: 8 (two columns of
// four blocks) where the march takes eight rays (a CPU device with enough work planned), else 2
// (one above the other): on a GPU each chain costs registers and a frame's blocks are few
// threads already, and a CPU device's single 1280x720 still does not win back compiling the
// larger shader.
int coneChainsFor(int marchRays);
// The workgroups of march_cone.comp for a tile: one invocation per `chains` blocks of
// FRAC_CONE_BLOCK pixels a side that the tile touches (blocks are the frame's, so a tile edge
// may cut one).
gpu::WorkGroups coneGroupsFor(glm::ivec4 tile, int chains);
// The cone image's size: a texel per block of the frame.
glm::ivec2 coneBlocks(glm::ivec2 resolution);
// The block list's bytes (shaders/block_list.glsl): room for every block that a tile of
// `tileSize` pixels a side touches, wherever it lies (a tile's side spans at most
// tileSize / FRAC_CONE_BLOCK + 2 blocks), and no more than the frame has.
uint64_t blockListBytes(glm::ivec2 resolution, int tileSize);
// Whether the march comes in parts (march.comp, FRAC_MARCH_PHASE): with eight rays per
// invocation, where `allowed` (RendererOptions::marchInParts), in tiles no larger than
// FRAC_CONTINUATION_PITCH (a continued ray's pixel in its tile is kept exact in a float). With
// two rays, a row is one block of 16 rays, whose longest ray leaves fewer lanes idle
// (docs/shading.md, step 16).
bool marchesInParts(int marchRays, bool allowed, int tileSize);
// The continuation image of the march in parts (march.comp saveRay): two halves, one list of
// rays going on each (one is read while the next is written), each a texel per pixel of the
// largest tile, which is how many rays of a tile can go on, in rows of FRAC_CONTINUATION_WIDTH
// texels.
glm::ivec2 continuationSize(glm::ivec2 resolution, int tileSize);

// A frame pass's pipeline and what it binds (its source's bindings, shader/pass_bindings.h):
// bindings 0 and 1 the frame's numbers, as a uniform block and as a storage buffer
// (shaders/frame_blocks.glsl says why), then the pass's own, and `pushBytes` of push constants.
struct Pass {
  gpu::Pipeline pipeline;
  shader::PassBindings bindings;
};
Pass buildPass(gpu::Context& context, const shader::ShaderCompiler& compiler, const shader::ShaderSource& source,
               uint32_t pushBytes);

// The resource for a pass's binding of that name.
struct NamedResource {
  std::string_view name;
  gpu::Resource resource;
};
// A bind group of `pass`: `frame` (gpu::BufferUsage::UniformAndStorage) for both of its views,
// then each binding's resource by name. Each binding must be named exactly once, by a resource
// of its kind (an image of its texel format); anything else is an InternalError.
gpu::BindGroup bindPass(gpu::Context& context, const Pass& pass, const gpu::Buffer& frame,
                        const std::vector<NamedResource>& resources);

// The hit list (shaders/hit_list.glsl): whether it holds every pixel of the frame within
// kHitListBudgetBytes and one storage buffer of `maxStorageBufferBytes` (then HBAO and its blur
// run over it), how many pixels it holds (the frame's, or else a tile's of `tileSize` pixels a
// side), and its bytes. 64 MiB: every pixel of a 5120x2880 frame; barely touched, since only
// hits are listed (a CPU device does not fault it in ahead: gpu/prefault.h).
inline constexpr uint64_t kHitListBudgetBytes = uint64_t{64} << 20;
// `limitBytes`: hitListLimitBytes, the smaller of the two (budgetBytes 0: kHitListBudgetBytes).
uint64_t hitListLimitBytes(uint64_t maxStorageBufferBytes, uint64_t budgetBytes = 0);
bool hitListCovers(glm::ivec2 resolution, uint64_t limitBytes);
uint64_t hitListPixels(glm::ivec2 resolution, int tileSize, uint64_t limitBytes);
uint64_t hitListBytes(uint64_t pixels);
// The workgroups of a pass over `hits` listed hits (HBAO, the blur, shade; FRAC_LIST_WORKGROUP a workgroup,
// hit_list.glsl): a row of at most `groupsPerRow` (the device's limit of workgroups in x, 65535
// on lavapipe, which 4.2 M hits would pass), then as many rows as it takes.
gpu::WorkGroups hitGroupsFor(uint32_t hits, uint32_t groupsPerRow);
// The most workgroups one indirect dispatch of a tile can grow to (the march's over the block
// list, the surface pass's over the tile's hits; x only): a tile of `tileSize` pixels a side.
// Within 65535, the least a Vulkan device takes, up to tiles of 2888 pixels.
uint64_t largestTileGroups(glm::ivec2 resolution, int tileSize);
inline constexpr uint64_t kLeastMaxWorkGroups = 65535;  // Vulkan's minimum maxComputeWorkGroupCount

}  // namespace fracaleido::render
