#include "render/passes.h"

#include <algorithm>
#include <numeric>

#include "core/errors.h"
#include "shaders/shared/frame_abi.h"

namespace fracaleido::render {

gpu::WorkGroups groupsFor(glm::ivec4 tile) {
  const auto cover = [](int pixels) {
    return static_cast<uint32_t>((pixels + FRAC_WORKGROUP_SIZE - 1) / FRAC_WORKGROUP_SIZE);
  };
  return {cover(tile.z), cover(tile.w), 1};
}

int tileSizeFor(const gpu::DeviceInfo& device) { return device.type == "cpu" ? FRAC_CONTINUATION_PITCH : 512; }

int marchRaysFor(const gpu::DeviceInfo& device, uint64_t plannedPixels) {
  return device.type == "cpu" && plannedPixels >= kEightRayPixels ? 8 : 2;
}

int surfaceChainsFor(const gpu::DeviceInfo& device, int marchRays) {
  if (device.type != "cpu") return 2;
  return marchRays == 8 ? 8 : 4;
}

int shadowRaysFor(const gpu::DeviceInfo& device) { return device.type == "cpu" ? 4 : 2; }

int coneChainsFor(int marchRays) { return marchRays == 8 ? 8 : 2; }

gpu::WorkGroups coneGroupsFor(glm::ivec4 tile, int chains) {
  const auto blockOf = [](int pixel) { return pixel / FRAC_CONE_BLOCK; };
  const int columns = blockOf(tile.x + tile.z - 1) - blockOf(tile.x) + 1;
  const int rows = blockOf(tile.y + tile.w - 1) - blockOf(tile.y) + 1;
  if (chains == 8) return groupsFor({0, 0, (columns + 1) / 2, (rows + 3) / 4});  // two columns of four blocks
  return groupsFor({0, 0, columns, (rows + 1) / 2});                             // two blocks, one above the other
}

bool marchesInParts(int marchRays, bool allowed, int tileSize) {
  return allowed && marchRays == 8 && tileSize <= FRAC_CONTINUATION_PITCH;
}

glm::ivec2 continuationSize(glm::ivec2 resolution, int tileSize) {
  const glm::ivec2 tile = glm::min(resolution, glm::ivec2(std::max(1, tileSize)));
  const int64_t pixels = int64_t{tile.x} * tile.y;
  const int rowsPerList = static_cast<int>((pixels + FRAC_CONTINUATION_WIDTH - 1) / FRAC_CONTINUATION_WIDTH);
  return {FRAC_CONTINUATION_WIDTH, 2 * rowsPerList};
}

glm::ivec2 coneBlocks(glm::ivec2 resolution) { return (resolution + FRAC_CONE_BLOCK - 1) / FRAC_CONE_BLOCK; }

uint64_t blockListBytes(glm::ivec2 resolution, int tileSize) {
  const glm::ivec2 blocks = glm::min(coneBlocks(resolution), glm::ivec2(std::max(1, tileSize) / FRAC_CONE_BLOCK + 2));
  return (FRAC_BLOCK_LIST_HEADER + static_cast<uint64_t>(blocks.x) * static_cast<uint64_t>(blocks.y)) *
         sizeof(uint32_t);
}

Pass buildPass(gpu::Context& context, const shader::ShaderCompiler& compiler, const shader::ShaderSource& source,
               uint32_t pushBytes) {
  std::vector<gpu::BindingKind> kinds{gpu::BindingKind::UniformBuffer, gpu::BindingKind::StorageBuffer};
  for (const shader::PassBinding& binding : source.bindings)
    kinds.push_back(binding.kind == shader::PassBinding::Kind::Image ? gpu::BindingKind::StorageImage
                                                                     : gpu::BindingKind::StorageBuffer);
  const shader::CompiledShader compiled = compiler.compile(source);
  return {context.createPipeline({source.name, compiled.spirv, std::move(kinds), pushBytes}), source.bindings};
}

namespace {
// Whether `resource` fits `binding`: a buffer for a buffer, an image of its texel format for an image.
bool fits(const shader::PassBinding& binding, const gpu::Resource& resource) {
  if (binding.kind == shader::PassBinding::Kind::Buffer) return std::holds_alternative<const gpu::Buffer*>(resource);
  const auto* const* image = std::get_if<const gpu::Image*>(&resource);
  if (!image) return false;
  const gpu::ImagePrecision precision =
      binding.format == shader::TexelFormat::Rgba16f ? gpu::ImagePrecision::Float16 : gpu::ImagePrecision::Float32;
  return (*image)->precision() == precision;
}
}  // namespace

gpu::BindGroup bindPass(gpu::Context& context, const Pass& pass, const gpu::Buffer& frame,
                        const std::vector<NamedResource>& resources) {
  const std::string& name = pass.pipeline.name();
  std::vector<gpu::Resource> bound{&frame, &frame};
  for (const shader::PassBinding& binding : pass.bindings) {
    const auto named = [&](const NamedResource& r) { return r.name == binding.name; };
    if (std::count_if(resources.begin(), resources.end(), named) != 1)
      throw InternalError(name + ": binding '" + binding.name + "' needs exactly one resource of that name");
    const NamedResource& resource = *std::find_if(resources.begin(), resources.end(), named);
    if (!fits(binding, resource.resource))
      throw InternalError(name + ": the resource for '" + binding.name + "' is not of its kind or texel format");
    bound.push_back(resource.resource);
  }
  if (resources.size() != pass.bindings.size())
    throw InternalError(name + ": " + std::to_string(resources.size()) + " resources for its " +
                        std::to_string(pass.bindings.size()) + " bindings (one it does not have?)");
  return context.createBindGroup(pass.pipeline, bound);
}

uint64_t hitListBytes(uint64_t pixels) { return (FRAC_HIT_LIST_HEADER + pixels) * sizeof(uint32_t); }

uint64_t hitListLimitBytes(uint64_t maxStorageBufferBytes, uint64_t budgetBytes) {
  return std::min(maxStorageBufferBytes, budgetBytes > 0 ? budgetBytes : kHitListBudgetBytes);
}

bool hitListCovers(glm::ivec2 resolution, uint64_t limitBytes) {
  return hitListBytes(static_cast<uint64_t>(resolution.x) * static_cast<uint64_t>(resolution.y)) <= limitBytes;
}

uint64_t hitListPixels(glm::ivec2 resolution, int tileSize, uint64_t limitBytes) {
  const auto side = [&](int pixels) { return static_cast<uint64_t>(std::min(pixels, std::max(1, tileSize))); };
  return hitListCovers(resolution, limitBytes)
             ? static_cast<uint64_t>(resolution.x) * static_cast<uint64_t>(resolution.y)
             : side(resolution.x) * side(resolution.y);
}

gpu::WorkGroups hitGroupsFor(uint32_t hits, uint32_t groupsPerRow) {
  constexpr uint32_t kGroup = FRAC_LIST_WORKGROUP;
  const uint32_t groups = (hits + kGroup - 1) / kGroup, row = std::max(1u, groupsPerRow);
  if (groups <= row) return {groups, 1, 1};
  return {row, (groups + row - 1) / row, 1};
}

uint64_t largestTileGroups(glm::ivec2 resolution, int tileSize) {
  const auto side = [&](int pixels) { return static_cast<uint64_t>(std::min(pixels, std::max(1, tileSize))); };
  const uint64_t tilePixels = side(resolution.x) * side(resolution.y);
  const uint64_t surfaceGroups =
      (tilePixels + FRAC_SURFACE_WORKGROUP * FRAC_SURFACE_HITS - 1) / (FRAC_SURFACE_WORKGROUP * FRAC_SURFACE_HITS);
  const uint64_t blocks = blockListBytes(resolution, tileSize) / sizeof(uint32_t) - FRAC_BLOCK_LIST_HEADER;
  const uint64_t marchGroups = (blocks + FRAC_MARCH_GROUP_BLOCKS - 1) / FRAC_MARCH_GROUP_BLOCKS;
  const uint64_t continuedGroups = (tilePixels + FRAC_MARCH_GROUP_RAYS - 1) / FRAC_MARCH_GROUP_RAYS;
  return std::max({surfaceGroups, marchGroups, continuedGroups});
}

}  // namespace fracaleido::render
