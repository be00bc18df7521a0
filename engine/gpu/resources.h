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

namespace fracaleido::gpu {

// What a buffer is for; decides its Vulkan usage flags. All buffers are host-visible and
// persistently mapped (lavapipe has one memory type anyway; a discrete GPU reads them over PCIe).
enum class BufferUsage {
  Uniform,   // a uniform block (std140)
  Storage,   // a shader storage buffer (std430)
  Readback,  // the destination of Commands::copyImageToBuffer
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

// A 2D RGBA32F storage image, device-local where the device has such memory. It stays in the
// GENERAL layout between commands (Commands::copyImageToBuffer transitions around its copy).
class Image {
 public:
  Image();
  ~Image();
  Image(Image&&) noexcept;
  Image& operator=(Image&&) noexcept;

  uint32_t width() const;
  uint32_t height() const;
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

  // Makes compute-shader writes recorded (or submitted) before visible to compute shaders
  // recorded after: between a pass that writes an image and one that reads it.
  void computeBarrier();

  // Makes compute-shader writes to buffers visible to the host once the submission returns
  // (record it last when the host reads a storage buffer the pass wrote).
  void hostReadBarrier();

  // Copies the whole image, tightly packed rows, into `buffer` (BufferUsage::Readback, at
  // least image.byteSize() bytes), made visible to the host when the submission returns.
  // Waits for earlier compute writes itself.
  void copyImageToBuffer(const Image& image, const Buffer& buffer);

  struct Impl;
  explicit Commands(Impl& impl) : impl_(&impl) {}

 private:
  Impl* impl_;
};

}  // namespace fracaleido::gpu
