// Buffers, images, compute pipelines, bind groups and the commands that use them.
#include <sys/mman.h>

#include <algorithm>
#include <cstdint>

#include "gpu/vulkan_objects.h"

namespace fracaleido::gpu {
namespace {

vk::DescriptorType descriptorType(BindingKind kind) {
  switch (kind) {
    case BindingKind::UniformBuffer:
      return vk::DescriptorType::eUniformBuffer;
    case BindingKind::StorageBuffer:
      return vk::DescriptorType::eStorageBuffer;
    case BindingKind::StorageImage:
      return vk::DescriptorType::eStorageImage;
  }
  throw InternalError("unknown gpu::BindingKind");
}

const char* kindName(BindingKind kind) {
  switch (kind) {
    case BindingKind::UniformBuffer:
      return "a uniform buffer";
    case BindingKind::StorageBuffer:
      return "a storage buffer";
    case BindingKind::StorageImage:
      return "a storage image";
  }
  return "?";
}

vk::BufferUsageFlags usageFlags(BufferUsage usage) {
  switch (usage) {
    case BufferUsage::Uniform:
      return vk::BufferUsageFlagBits::eUniformBuffer;
    case BufferUsage::UniformAndStorage:
      return vk::BufferUsageFlagBits::eUniformBuffer | vk::BufferUsageFlagBits::eStorageBuffer;
    case BufferUsage::Storage:
      return vk::BufferUsageFlagBits::eStorageBuffer;
    case BufferUsage::StorageAndIndirect:
      return vk::BufferUsageFlagBits::eStorageBuffer | vk::BufferUsageFlagBits::eIndirectBuffer;
    case BufferUsage::Readback:
      return vk::BufferUsageFlagBits::eTransferDst;
    case BufferUsage::Upload:
      return vk::BufferUsageFlagBits::eTransferSrc;
  }
  throw InternalError("unknown gpu::BufferUsage");
}

const vk::ImageSubresourceRange kColorRange(vk::ImageAspectFlagBits::eColor, 0, 1, 0, 1);

// A layout change of a whole colour image, also ordering the given accesses.
vk::ImageMemoryBarrier layoutBarrier(vk::Image image, vk::ImageLayout from, vk::ImageLayout to,
                                     vk::AccessFlags srcAccess, vk::AccessFlags dstAccess) {
  return vk::ImageMemoryBarrier(srcAccess, dstAccess, from, to, VK_QUEUE_FAMILY_IGNORED, VK_QUEUE_FAMILY_IGNORED, image,
                                kColorRange);
}

// On a CPU device (lavapipe) device memory is host memory that Mesa took from malloc, and the
// shaders touch it for the first time page by page: a 1280x720 frame's images are some 25,000
// faults of 4 KiB pages, which are dear (a VM here). Transparent huge pages (asked for with
// MADV_HUGEPAGE, as the kernel's default `madvise` mode wants) make them 2 MiB faults: the
// whole devils-axis `still` process at 1280x720 1.18 -> 1.07 s (page faults 54,000 ->
// 32,500), at 3840x2160 7.6 -> 5.5 s. Then the pages are faulted in ahead on the context's
// prefault thread (prefault.h). Only the pages inside the allocation are advised; a failure
// only costs the speed-up. Not on GPUs: their host-visible memory is a driver mapping the
// advice has no say in.
void prepareCpuDeviceMemory(Context::Impl& ctx, vk::raii::DeviceMemory& memory, uint32_t type, vk::DeviceSize bytes) {
  if (ctx.info.type != "cpu") return;
  if (!(ctx.memory.memoryTypes[type].propertyFlags & vk::MemoryPropertyFlagBits::eHostVisible)) return;
  constexpr uintptr_t kPage = 4096;
  auto* mapped = static_cast<std::byte*>(memory.mapMemory(0, VK_WHOLE_SIZE));
  const auto first = reinterpret_cast<uintptr_t>(mapped);
  const uintptr_t start = (first + kPage - 1) & ~(kPage - 1), end = (first + bytes) & ~(kPage - 1);
  if (end > start) madvise(reinterpret_cast<void*>(start), end - start, MADV_HUGEPAGE);
  // lavapipe's mapping is the allocation itself, valid until the memory is freed.
  ctx.prefaulter.populate(mapped, static_cast<size_t>(bytes));
  memory.unmapMemory();
}

}  // namespace

// --- the move-only PIMPL shells -----------------------------------------------------------
#define FRACALEIDO_GPU_PIMPL(Type)                  \
  Type::Type() = default;                           \
  Type::~Type() = default;                          \
  Type::Type(Type&&) noexcept = default;            \
  Type& Type::operator=(Type&&) noexcept = default; \
  Type::Type(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
FRACALEIDO_GPU_PIMPL(Buffer)
FRACALEIDO_GPU_PIMPL(Image)
FRACALEIDO_GPU_PIMPL(Pipeline)
FRACALEIDO_GPU_PIMPL(BindGroup)
FRACALEIDO_GPU_PIMPL(TimestampPool)
#undef FRACALEIDO_GPU_PIMPL

size_t Buffer::size() const { return impl_->size; }
std::span<std::byte> Buffer::bytes() { return {impl_->mapped, impl_->size}; }
std::span<const std::byte> Buffer::bytes() const { return {impl_->mapped, impl_->size}; }

uint32_t Image::width() const { return impl_->width; }
uint32_t Image::height() const { return impl_->height; }
ImagePrecision Image::precision() const { return impl_->precision; }
size_t Image::byteSize() const { return size_t{impl_->width} * impl_->height * texelBytes(impl_->precision); }

const std::string& Pipeline::name() const { return impl_->name; }

uint32_t TimestampPool::count() const { return impl_->count; }

std::vector<double> TimestampPool::readNanoseconds(uint32_t first, uint32_t n) const {
  if (n == 0) return {};
  if (first >= impl_->count || n > impl_->count - first)
    throw InternalError("TimestampPool::readNanoseconds: slots " + std::to_string(first) + ".." +
                        std::to_string(first + n - 1) + " of a pool of " + std::to_string(impl_->count));
  return guarded("reading timestamps", [&] {
    // WAIT: the submission has returned, so this never blocks for long; 64-bit ticks.
    const auto [result, ticks] =
        impl_->pool.getResults<uint64_t>(first, n, n * sizeof(uint64_t), sizeof(uint64_t),
                                         vk::QueryResultFlagBits::e64 | vk::QueryResultFlagBits::eWait);
    if (result != vk::Result::eSuccess)
      throw Failure("Vulkan error while reading timestamps: vkGetQueryPoolResults returned " + resultName(result));
    std::vector<double> nanoseconds;
    for (const uint64_t tick : ticks)
      nanoseconds.push_back(static_cast<double>(tick & impl_->validMask) * impl_->nanosecondsPerTick);
    return nanoseconds;
  });
}

// --- factories --------------------------------------------------------------------------
Buffer Context::createBuffer(size_t bytes, BufferUsage usage) {
  if (bytes == 0) throw InternalError("gpu::Context::createBuffer: a buffer needs at least one byte");
  return guarded("creating a " + std::to_string(bytes) + "-byte buffer", [&] {
    Impl& ctx = *impl_;
    vk::raii::Buffer buffer(ctx.device,
                            vk::BufferCreateInfo({}, bytes, usageFlags(usage), vk::SharingMode::eExclusive));
    const vk::MemoryRequirements needs = buffer.getMemoryRequirements();
    // Host-cached memory makes reading results back fast on GPUs whose host-visible memory is
    // otherwise write-combined; lavapipe has one type with every flag.
    // A hit list (StorageAndIndirect) takes the shaders' atomics: in the GPU's own memory where
    // some is host-visible (the host touches only its header).
    const vk::MemoryPropertyFlags preferred =
        usage == BufferUsage::Readback             ? vk::MemoryPropertyFlags(vk::MemoryPropertyFlagBits::eHostCached)
        : usage == BufferUsage::StorageAndIndirect ? vk::MemoryPropertyFlags(vk::MemoryPropertyFlagBits::eDeviceLocal)
                                                   : vk::MemoryPropertyFlags{};
    const uint32_t type =
        findMemoryType(ctx.memory, needs.memoryTypeBits,
                       vk::MemoryPropertyFlagBits::eHostVisible | vk::MemoryPropertyFlagBits::eHostCoherent, preferred);
    ctx.fireInjectedFault({Context::Fault::OutOfMemoryAtAllocation}, "vkAllocateMemory");
    vk::raii::DeviceMemory memory(ctx.device, vk::MemoryAllocateInfo(needs.size, type));
    // A hit list (StorageAndIndirect) is touched only as far as a frame has hits: not faulted in ahead.
    if (usage != BufferUsage::StorageAndIndirect) prepareCpuDeviceMemory(ctx, memory, type, needs.size);
    buffer.bindMemory(*memory, 0);
    ctx.stats.bufferBytesCreated += bytes;
    auto* mapped = static_cast<std::byte*>(memory.mapMemory(0, VK_WHOLE_SIZE));
    return Buffer(
        std::make_unique<Buffer::Impl>(Buffer::Impl{std::move(memory), std::move(buffer), mapped, bytes, usage}));
  });
}

Image Context::createImage(uint32_t width, uint32_t height, ImagePrecision precision) {
  if (width == 0 || height == 0 || width > impl_->limits.maxImageDimension2D ||
      height > impl_->limits.maxImageDimension2D)
    throw Failure("cannot create a " + std::to_string(width) + "x" + std::to_string(height) + " image on " +
                  impl_->info.name + ": each side must be 1.." + std::to_string(impl_->limits.maxImageDimension2D));
  return guarded("creating a " + std::to_string(width) + "x" + std::to_string(height) + " image", [&] {
    Impl& ctx = *impl_;
    const vk::Format format =
        precision == ImagePrecision::Float16 ? vk::Format::eR16G16B16A16Sfloat : vk::Format::eR32G32B32A32Sfloat;
    const vk::ImageCreateInfo info(
        {}, vk::ImageType::e2D, format, vk::Extent3D(width, height, 1), 1, 1, vk::SampleCountFlagBits::e1,
        vk::ImageTiling::eOptimal,
        vk::ImageUsageFlagBits::eStorage | vk::ImageUsageFlagBits::eTransferSrc | vk::ImageUsageFlagBits::eTransferDst,
        vk::SharingMode::eExclusive, {}, vk::ImageLayout::eUndefined);
    vk::raii::Image image(ctx.device, info);
    const vk::MemoryRequirements needs = image.getMemoryRequirements();
    const uint32_t type =
        findMemoryType(ctx.memory, needs.memoryTypeBits, {}, vk::MemoryPropertyFlagBits::eDeviceLocal);
    ctx.fireInjectedFault({Context::Fault::OutOfMemoryAtAllocation}, "vkAllocateMemory");
    vk::raii::DeviceMemory memory(ctx.device, vk::MemoryAllocateInfo(needs.size, type));
    prepareCpuDeviceMemory(ctx, memory, type, needs.size);
    image.bindMemory(*memory, 0);
    ctx.stats.imageBytesCreated += uint64_t{width} * height * texelBytes(precision);
    vk::raii::ImageView view(ctx.device,
                             vk::ImageViewCreateInfo({}, *image, vk::ImageViewType::e2D, format, {}, kColorRange));
    // Images live in GENERAL (storage images need it); move there once, here.
    ctx.submit([&](const vk::raii::CommandBuffer& cb) {
      cb.pipelineBarrier(vk::PipelineStageFlagBits::eTopOfPipe, vk::PipelineStageFlagBits::eComputeShader, {}, {}, {},
                         layoutBarrier(*image, vk::ImageLayout::eUndefined, vk::ImageLayout::eGeneral, {},
                                       vk::AccessFlagBits::eShaderRead | vk::AccessFlagBits::eShaderWrite));
    });
    return Image(std::make_unique<Image::Impl>(
        Image::Impl{std::move(memory), std::move(image), std::move(view), width, height, precision}));
  });
}

Pipeline Context::createPipeline(const PipelineDesc& desc) {
  if (desc.pushConstantBytes > impl_->limits.maxPushConstantBytes || desc.pushConstantBytes % 4 != 0)
    throw InternalError("pipeline '" + desc.name + "': " + std::to_string(desc.pushConstantBytes) +
                        " bytes of push constants (must be a multiple of 4, at most " +
                        std::to_string(impl_->limits.maxPushConstantBytes) + " on this device)");
  if (desc.spirv.empty()) throw InternalError("pipeline '" + desc.name + "': no SPIR-V");
  return guarded("creating compute pipeline '" + desc.name + "'", [&] {
    Impl& ctx = *impl_;
    std::vector<vk::DescriptorSetLayoutBinding> bindings;
    for (size_t i = 0; i < desc.bindings.size(); ++i)
      bindings.emplace_back(static_cast<uint32_t>(i), descriptorType(desc.bindings[i]), 1,
                            vk::ShaderStageFlagBits::eCompute);
    vk::raii::DescriptorSetLayout setLayout(ctx.device, vk::DescriptorSetLayoutCreateInfo({}, bindings));

    const vk::PushConstantRange pushRange(vk::ShaderStageFlagBits::eCompute, 0, desc.pushConstantBytes);
    const vk::DescriptorSetLayout setLayoutHandle = *setLayout;
    vk::PipelineLayoutCreateInfo layoutInfo({}, setLayoutHandle);
    if (desc.pushConstantBytes > 0) layoutInfo.setPushConstantRanges(pushRange);
    vk::raii::PipelineLayout layout(ctx.device, layoutInfo);

    const vk::raii::ShaderModule module(ctx.device,
                                        vk::ShaderModuleCreateInfo({}, desc.spirv.size_bytes(), desc.spirv.data()));
    const vk::PipelineShaderStageCreateInfo stage({}, vk::ShaderStageFlagBits::eCompute, *module, "main");
    vk::raii::Pipeline pipeline(ctx.device, nullptr, vk::ComputePipelineCreateInfo({}, stage, *layout));
    ++ctx.stats.pipelinesCreated;
    return Pipeline(
        std::make_unique<Pipeline::Impl>(Pipeline::Impl{desc.name, desc.bindings, desc.pushConstantBytes,
                                                        std::move(setLayout), std::move(layout), std::move(pipeline)}));
  });
}

TimestampPool Context::createTimestampPool(uint32_t count) {
  if (count == 0) throw InternalError("gpu::Context::createTimestampPool: a pool needs at least one slot");
  if (!supportsTimestamps())
    throw InternalError("gpu::Context::createTimestampPool: " + impl_->info.name + " cannot write timestamps");
  return guarded("creating a pool of " + std::to_string(count) + " timestamps", [&] {
    Impl& ctx = *impl_;
    vk::raii::QueryPool pool(ctx.device, vk::QueryPoolCreateInfo({}, vk::QueryType::eTimestamp, count));
    const uint64_t mask = ctx.timestampValidBits >= 64 ? ~uint64_t{0} : (uint64_t{1} << ctx.timestampValidBits) - 1;
    return TimestampPool(
        std::make_unique<TimestampPool::Impl>(TimestampPool::Impl{std::move(pool), count, ctx.timestampPeriod, mask}));
  });
}

BindGroup Context::createBindGroup(const Pipeline& pipeline, std::span<const Resource> resources) {
  const Pipeline::Impl& p = pipeline.impl();
  if (resources.size() != p.bindings.size())
    throw InternalError("pipeline '" + p.name + "' has " + std::to_string(p.bindings.size()) + " bindings, given " +
                        std::to_string(resources.size()) + " resources");
  for (size_t i = 0; i < resources.size(); ++i) {
    const bool isImage = std::holds_alternative<const Image*>(resources[i]);
    const bool wantsImage = p.bindings[i] == BindingKind::StorageImage;
    const bool isNull =
        isImage ? std::get<const Image*>(resources[i]) == nullptr : std::get<const Buffer*>(resources[i]) == nullptr;
    if (isImage != wantsImage || isNull)
      throw InternalError("pipeline '" + p.name + "' binding " + std::to_string(i) + " needs " +
                          kindName(p.bindings[i]));
  }
  return guarded("creating the bindings of pipeline '" + p.name + "'", [&] {
    Impl& ctx = *impl_;
    std::vector<vk::DescriptorPoolSize> sizes;
    for (BindingKind kind : p.bindings) {
      const vk::DescriptorType type = descriptorType(kind);
      auto it = std::find_if(sizes.begin(), sizes.end(), [&](const auto& s) { return s.type == type; });
      if (it == sizes.end())
        sizes.emplace_back(type, 1);
      else
        ++it->descriptorCount;
    }
    // FreeDescriptorSet: vk::raii::DescriptorSet frees itself on destruction.
    vk::raii::DescriptorPool pool(
        ctx.device, vk::DescriptorPoolCreateInfo(vk::DescriptorPoolCreateFlagBits::eFreeDescriptorSet, 1, sizes));
    const vk::DescriptorSetLayout layout = *p.setLayout;
    vk::raii::DescriptorSets sets(ctx.device, vk::DescriptorSetAllocateInfo(*pool, layout));
    vk::raii::DescriptorSet set = std::move(sets.front());

    // Sized up front: the writes point into these vectors.
    std::vector<vk::DescriptorBufferInfo> bufferInfos(resources.size());
    std::vector<vk::DescriptorImageInfo> imageInfos(resources.size());
    std::vector<vk::WriteDescriptorSet> writes;
    for (size_t i = 0; i < resources.size(); ++i) {
      vk::WriteDescriptorSet write(*set, static_cast<uint32_t>(i), 0, 1, descriptorType(p.bindings[i]));
      if (const auto* image = std::get_if<const Image*>(&resources[i])) {
        imageInfos[i] = vk::DescriptorImageInfo({}, *(*image)->impl().view, vk::ImageLayout::eGeneral);
        write.setPImageInfo(&imageInfos[i]);
      } else {
        const Buffer* buffer = std::get<const Buffer*>(resources[i]);
        bufferInfos[i] = vk::DescriptorBufferInfo(*buffer->impl().buffer, 0, buffer->size());
        write.setPBufferInfo(&bufferInfos[i]);
      }
      writes.push_back(write);
    }
    ctx.device.updateDescriptorSets(writes, {});
    return BindGroup(std::make_unique<BindGroup::Impl>(BindGroup::Impl{&p, std::move(pool), std::move(set)}));
  });
}

// --- commands ---------------------------------------------------------------------------
namespace {
// What every dispatch checks and binds before it records the dispatch itself.
void bindForDispatch(const vk::raii::CommandBuffer& cb, const Pipeline& pipeline, const BindGroup& group,
                     std::span<const std::byte> push) {
  const Pipeline::Impl& p = pipeline.impl();
  if (group.impl().pipeline != &p)
    throw InternalError("dispatch of pipeline '" + p.name + "' with bindings made for another pipeline");
  if (push.size() != p.pushConstantBytes)
    throw InternalError("dispatch of pipeline '" + p.name + "' with " + std::to_string(push.size()) +
                        " bytes of push constants, expected " + std::to_string(p.pushConstantBytes));
  cb.bindPipeline(vk::PipelineBindPoint::eCompute, *p.pipeline);
  const vk::DescriptorSet set = *group.impl().set;
  cb.bindDescriptorSets(vk::PipelineBindPoint::eCompute, *p.layout, 0, set, {});
  if (!push.empty())
    cb.pushConstants<std::byte>(*p.layout, vk::ShaderStageFlagBits::eCompute, 0,
                                vk::ArrayProxy<const std::byte>(static_cast<uint32_t>(push.size()), push.data()));
}
}  // namespace

void Commands::dispatch(const Pipeline& pipeline, const BindGroup& group, WorkGroups groups,
                        std::span<const std::byte> push) {
  const uint32_t counts[3] = {groups.x, groups.y, groups.z};
  for (int i = 0; i < 3; ++i)
    if (counts[i] > impl_->limits.maxWorkGroupCount[i])
      throw InternalError("dispatch of pipeline '" + pipeline.impl().name + "': " + std::to_string(counts[i]) +
                          " workgroups exceed the device limit " + std::to_string(impl_->limits.maxWorkGroupCount[i]));
  bindForDispatch(impl_->commandBuffer, pipeline, group, push);
  impl_->commandBuffer.dispatch(groups.x, groups.y, groups.z);
  ++impl_->stats.dispatches;
}

void Commands::dispatchIndirect(const Pipeline& pipeline, const BindGroup& group, const Buffer& counts, size_t offset,
                                std::span<const std::byte> push) {
  const Buffer::Impl& buf = counts.impl();
  if (buf.usage != BufferUsage::StorageAndIndirect || offset % 4 != 0 || buf.size < offset ||
      buf.size - offset < 3 * sizeof(uint32_t))
    throw InternalError("indirect dispatch of pipeline '" + pipeline.impl().name +
                        "': its counts need three uint32 at a multiple of 4 in a StorageAndIndirect buffer");
  bindForDispatch(impl_->commandBuffer, pipeline, group, push);
  impl_->commandBuffer.dispatchIndirect(*buf.buffer, offset);
  ++impl_->stats.dispatches;
}

void Commands::computeBarrier() {
  const vk::MemoryBarrier barrier(vk::AccessFlagBits::eShaderWrite, vk::AccessFlagBits::eShaderRead |
                                                                        vk::AccessFlagBits::eShaderWrite |
                                                                        vk::AccessFlagBits::eIndirectCommandRead);
  impl_->commandBuffer.pipelineBarrier(
      vk::PipelineStageFlagBits::eComputeShader,
      vk::PipelineStageFlagBits::eComputeShader | vk::PipelineStageFlagBits::eDrawIndirect, {}, barrier, {}, {});
}

void Commands::hostReadBarrier() {
  const vk::MemoryBarrier barrier(vk::AccessFlagBits::eShaderWrite, vk::AccessFlagBits::eHostRead);
  impl_->commandBuffer.pipelineBarrier(vk::PipelineStageFlagBits::eComputeShader, vk::PipelineStageFlagBits::eHost, {},
                                       barrier, {}, {});
}

void Commands::copyImageToBuffer(const Image& image, const Buffer& buffer) {
  copyImageRowsToBuffer(image, 0, image.height(), buffer);
}

void Commands::copyImageRowsToBuffer(const Image& image, uint32_t firstRow, uint32_t rowCount, const Buffer& buffer,
                                     size_t bufferOffset) {
  const Image::Impl& img = image.impl();
  const Buffer::Impl& buf = buffer.impl();
  const size_t bytes = size_t{img.width} * rowCount * texelBytes(img.precision);
  if (rowCount == 0 || firstRow > img.height || rowCount > img.height - firstRow)
    throw InternalError("copyImageRowsToBuffer: rows " + std::to_string(firstRow) + " + " + std::to_string(rowCount) +
                        " of a " + std::to_string(img.height) + "-row image");
  // Vulkan wants the offset a multiple of the texel size (16 bytes for rgba32f).
  if (buf.usage != BufferUsage::Readback || bufferOffset % 16 != 0 || buf.size < bufferOffset ||
      buf.size - bufferOffset < bytes)
    throw InternalError("copyImageToBuffer needs a Readback buffer of at least " + std::to_string(bytes) +
                        " bytes from offset " + std::to_string(bufferOffset) + " (a multiple of 16)");
  const vk::raii::CommandBuffer& cb = impl_->commandBuffer;
  using Stage = vk::PipelineStageFlagBits;
  using Access = vk::AccessFlagBits;
  // TRANSFER_SRC_OPTIMAL for the copy only (copying from GENERAL draws performance warnings),
  // then back to GENERAL so the next pass finds the image as it left it.
  cb.pipelineBarrier(Stage::eComputeShader, Stage::eTransfer, {}, {}, {},
                     layoutBarrier(*img.image, vk::ImageLayout::eGeneral, vk::ImageLayout::eTransferSrcOptimal,
                                   Access::eShaderWrite, Access::eTransferRead));
  const vk::BufferImageCopy region(
      bufferOffset, 0, 0, vk::ImageSubresourceLayers(vk::ImageAspectFlagBits::eColor, 0, 0, 1),
      vk::Offset3D(0, static_cast<int32_t>(firstRow), 0), vk::Extent3D(img.width, rowCount, 1));
  cb.copyImageToBuffer(*img.image, vk::ImageLayout::eTransferSrcOptimal, *buf.buffer, region);
  const vk::BufferMemoryBarrier toHost(Access::eTransferWrite, Access::eHostRead, VK_QUEUE_FAMILY_IGNORED,
                                       VK_QUEUE_FAMILY_IGNORED, *buf.buffer, bufferOffset, bytes);
  const vk::ImageMemoryBarrier back =
      layoutBarrier(*img.image, vk::ImageLayout::eTransferSrcOptimal, vk::ImageLayout::eGeneral, Access::eTransferRead,
                    Access::eShaderRead | Access::eShaderWrite);
  cb.pipelineBarrier(Stage::eTransfer, Stage::eComputeShader | Stage::eHost, {}, {}, toHost, back);
}

void Commands::copyBufferToImage(const Buffer& buffer, const Image& image) {
  const Image::Impl& img = image.impl();
  const Buffer::Impl& buf = buffer.impl();
  if (buf.usage != BufferUsage::Upload || buf.size < image.byteSize())
    throw InternalError("copyBufferToImage needs an Upload buffer of at least " + std::to_string(image.byteSize()) +
                        " bytes");
  const vk::raii::CommandBuffer& cb = impl_->commandBuffer;
  using Stage = vk::PipelineStageFlagBits;
  using Access = vk::AccessFlagBits;
  // TRANSFER_DST_OPTIMAL for the copy only, after earlier shader use; then GENERAL again.
  cb.pipelineBarrier(Stage::eComputeShader | Stage::eHost, Stage::eTransfer, {}, {}, {},
                     layoutBarrier(*img.image, vk::ImageLayout::eGeneral, vk::ImageLayout::eTransferDstOptimal,
                                   Access::eShaderRead | Access::eShaderWrite, Access::eTransferWrite));
  const vk::BufferImageCopy region(0, 0, 0, vk::ImageSubresourceLayers(vk::ImageAspectFlagBits::eColor, 0, 0, 1),
                                   vk::Offset3D(0, 0, 0), vk::Extent3D(img.width, img.height, 1));
  cb.copyBufferToImage(*buf.buffer, *img.image, vk::ImageLayout::eTransferDstOptimal, region);
  cb.pipelineBarrier(Stage::eTransfer, Stage::eComputeShader, {}, {}, {},
                     layoutBarrier(*img.image, vk::ImageLayout::eTransferDstOptimal, vk::ImageLayout::eGeneral,
                                   Access::eTransferWrite, Access::eShaderRead | Access::eShaderWrite));
}

void Commands::clearImage(const Image& image, glm::vec4 value) {
  const Image::Impl& img = image.impl();
  const vk::raii::CommandBuffer& cb = impl_->commandBuffer;
  using Stage = vk::PipelineStageFlagBits;
  using Access = vk::AccessFlagBits;
  // In GENERAL, where storage images live; after earlier shader use, before later.
  const vk::MemoryBarrier before(Access::eShaderRead | Access::eShaderWrite, Access::eTransferWrite);
  cb.pipelineBarrier(Stage::eComputeShader, Stage::eTransfer, {}, before, {}, {});
  cb.clearColorImage(*img.image, vk::ImageLayout::eGeneral,
                     vk::ClearColorValue(std::array<float, 4>{value.x, value.y, value.z, value.w}), kColorRange);
  const vk::MemoryBarrier after(Access::eTransferWrite, Access::eShaderRead | Access::eShaderWrite);
  cb.pipelineBarrier(Stage::eTransfer, Stage::eComputeShader, {}, after, {}, {});
}

void Commands::resetTimestamps(const TimestampPool& pool) {
  impl_->commandBuffer.resetQueryPool(*pool.impl().pool, 0, pool.count());
}

void Commands::writeTimestamp(const TimestampPool& pool, uint32_t slot) {
  if (slot >= pool.count())
    throw InternalError("writeTimestamp: slot " + std::to_string(slot) + " of a pool of " +
                        std::to_string(pool.count()));
  // Bottom of pipe: the time at which everything recorded before has completed.
  impl_->commandBuffer.writeTimestamp(vk::PipelineStageFlagBits::eBottomOfPipe, *pool.impl().pool, slot);
}

}  // namespace fracaleido::gpu
