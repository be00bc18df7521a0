#pragma once
// GPU objects a compute pass needs, in domain words and without Vulkan types: host-visible
// buffers, rgba32f storage images, compute pipelines, their bound resources (bind groups)
// and the commands recorded into one submission. Each object has exactly one owner
// (move-only; the Vulkan handles live behind a PIMPL in engine/gpu/*.cpp, as vk::raii).
//
// Lifetime: every object here must be destroyed before the gpu::Context that created it.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <type_traits>
#include <variant>
#include <vector>

#include <glm/vec4.hpp>

namespace fracaleido::gpu {

// What a buffer is for; decides its Vulkan usage flags. All buffers are host-visible and
// persistently mapped (lavapipe has one memory type anyway; a discrete GPU reads them over PCIe).
enum class BufferUsage {
  Uniform,             // a uniform block (std140)
  UniformAndStorage,   // a uniform block that shaders also read as a storage buffer (shaders/frame_blocks.glsl)
  Storage,             // a shader storage buffer (std430)
  StorageAndIndirect,  // a storage buffer that also holds the workgroup counts of Commands::dispatchIndirect
  Readback,            // the destination of Commands::copyImageToBuffer
  Upload,              // the source of Commands::copyBufferToImage
};

class Buffer {
 public:
  Buffer();
  ~Buffer();
  Buffer(Buffer&&) noexcept;
  Buffer& operator=(Buffer&&) noexcept;

  size_t size() const;  // bytes
  // The mapped memory. Host writes are visible to the next submission; device writes are
  // visible here once the submission that made them has returned (Context::submit waits).
  std::span<std::byte> bytes();
  std::span<const std::byte> bytes() const;

  // Internal to engine/gpu.
  struct Impl;
  explicit Buffer(std::unique_ptr<Impl> impl);
  Impl& impl() const { return *impl_; }

 private:
  std::unique_ptr<Impl> impl_;
};

// The channels of an image: four 32-bit floats, or four half floats (the AO images, whose
// values need no more: docs/shading.md, "AO").
enum class ImagePrecision { Float32, Float16 };
inline constexpr size_t texelBytes(ImagePrecision precision) { return precision == ImagePrecision::Float16 ? 8 : 16; }

// A 2D storage image of ImagePrecision texels, device-local where the device has such memory. It stays in the
// GENERAL layout between commands (the copies transition around themselves).
class Image {
 public:
  Image();
  ~Image();
  Image(Image&&) noexcept;
  Image& operator=(Image&&) noexcept;

  uint32_t width() const;
  uint32_t height() const;
  ImagePrecision precision() const;
  // Bytes of the tightly packed copy (width * height * 16): the size its readback buffer needs.
  size_t byteSize() const;

  struct Impl;
  explicit Image(std::unique_ptr<Impl> impl);
  Impl& impl() const { return *impl_; }

 private:
  std::unique_ptr<Impl> impl_;
};

// One binding of a compute shader's descriptor set 0, in binding order (0, 1, 2, ...).
enum class BindingKind { UniformBuffer, StorageBuffer, StorageImage };

struct PipelineDesc {
  std::string name;                   // for messages, e.g. "march.comp"
  std::span<const uint32_t> spirv;    // entry point "main"
  std::vector<BindingKind> bindings;  // set 0, binding i = bindings[i]
  uint32_t pushConstantBytes = 0;     // 0 = none; at most Context::limits().maxPushConstantBytes
};

class Pipeline {
 public:
  Pipeline();
  ~Pipeline();
  Pipeline(Pipeline&&) noexcept;
  Pipeline& operator=(Pipeline&&) noexcept;

  const std::string& name() const;

  struct Impl;
  explicit Pipeline(std::unique_ptr<Impl> impl);
  Impl& impl() const { return *impl_; }

 private:
  std::unique_ptr<Impl> impl_;
};

// The resources bound to a pipeline's bindings, one per binding, in binding order. The
// resources must outlive the group.
using Resource = std::variant<const Buffer*, const Image*>;

class BindGroup {
 public:
  BindGroup();
  ~BindGroup();
  BindGroup(BindGroup&&) noexcept;
  BindGroup& operator=(BindGroup&&) noexcept;

  struct Impl;
  explicit BindGroup(std::unique_ptr<Impl> impl);
  Impl& impl() const { return *impl_; }

 private:
  std::unique_ptr<Impl> impl_;
};

struct WorkGroups {
  uint32_t x = 1, y = 1, z = 1;
};

// Device timestamps: `count` slots that Commands::writeTimestamp fills while a submission
// runs, read on the host once Context::submit has returned. For measuring passes on the
// device itself (a host clock around a submission also counts recording and waiting).
class TimestampPool {
 public:
  TimestampPool();
  ~TimestampPool();
  TimestampPool(TimestampPool&&) noexcept;
  TimestampPool& operator=(TimestampPool&&) noexcept;

  uint32_t count() const;
  // Nanoseconds (the device's ticks times its timestampPeriod) of slots first..first+n-1,
  // which the last submission must have reset and written (InternalError if out of range).
  // Only differences between slots mean anything; the origin is the device's.
  std::vector<double> readNanoseconds(uint32_t first, uint32_t n) const;

  struct Impl;
  explicit TimestampPool(std::unique_ptr<Impl> impl);
  Impl& impl() const { return *impl_; }

 private:
  std::unique_ptr<Impl> impl_;
};

// Records into the command buffer of one Context::submit. Only valid inside that call.
class Commands {
 public:
  // Binds `pipeline` and `group` and dispatches `groups` workgroups. `push` must be exactly
  // the pipeline's pushConstantBytes (InternalError otherwise).
  void dispatch(const Pipeline& pipeline, const BindGroup& group, WorkGroups groups,
                std::span<const std::byte> push = {});
  template <class T>
  requires std::is_trivially_copyable_v<T>
  void dispatch(const Pipeline& pipeline, const BindGroup& group, WorkGroups groups, const T& push) {
    const std::span<const std::byte> bytes = std::as_bytes(std::span<const T, 1>(&push, 1));
    dispatch(pipeline, group, groups, bytes);
  }

  // Dispatches the workgroup counts (three uint32) that `counts` (BufferUsage::StorageAndIndirect)
  // holds at `offset` when the dispatch runs: a pass before it may have written them.
  void dispatchIndirect(const Pipeline& pipeline, const BindGroup& group, const Buffer& counts, size_t offset,
                        std::span<const std::byte> push = {});
  template <class T>
  requires std::is_trivially_copyable_v<T>
  void dispatchIndirect(const Pipeline& pipeline, const BindGroup& group, const Buffer& counts, size_t offset,
                        const T& push) {
    const std::span<const std::byte> bytes = std::as_bytes(std::span<const T, 1>(&push, 1));
    dispatchIndirect(pipeline, group, counts, offset, bytes);
  }

  // Makes compute-shader writes recorded (or submitted) before visible to compute shaders
  // recorded after, and to the workgroup counts of an indirect dispatch: between a pass that
  // writes an image or buffer and one that reads it.
  void computeBarrier();

  // Makes compute-shader writes to buffers visible to the host once the submission returns
  // (record it last when the host reads a storage buffer the pass wrote).
  void hostReadBarrier();

  // Copies the whole image, tightly packed rows, into `buffer` (BufferUsage::Readback, at
  // least image.byteSize() bytes), made visible to the host when the submission returns.
  // Waits for earlier compute writes itself.
  void copyImageToBuffer(const Image& image, const Buffer& buffer);
  // The same for rows firstRow..firstRow + rowCount - 1 only, into `buffer` from byte
  // `bufferOffset` (a multiple of 16) on: a band of a large image through a small buffer.
  // InternalError when the rows are not in the image or the buffer is too small for them.
  void copyImageRowsToBuffer(const Image& image, uint32_t firstRow, uint32_t rowCount, const Buffer& buffer,
                             size_t bufferOffset = 0);

  // Sets every texel of the image to `value`, ordered after the compute shaders recorded before
  // and before those recorded after.
  void clearImage(const Image& image, glm::vec4 value);

  // Fills the whole image from `buffer` (BufferUsage::Upload, at least image.byteSize() bytes
  // of tightly packed rgba32f texels), for the compute shaders recorded after it.
  void copyBufferToImage(const Buffer& buffer, const Image& image);

  // Makes every slot of `pool` writable again; record it in a submission before the
  // writeTimestamp calls that reuse the slots.
  void resetTimestamps(const TimestampPool& pool);
  // Records the time at which all commands recorded before it have finished into `slot`.
  void writeTimestamp(const TimestampPool& pool, uint32_t slot);

  struct Impl;
  explicit Commands(Impl& impl) : impl_(&impl) {}

 private:
  Impl* impl_;
};

}  // namespace fracaleido::gpu
