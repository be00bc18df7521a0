#pragma once
// The Vulkan context: instance, one physical device chosen by ContextOptions::device, a
// logical device with one compute queue, and the factories for the objects in resources.h.
// Headless and compute-only; needs Vulkan 1.2 or newer (lavapipe reports 1.3). This module
// knows nothing about fractals.
//
// Errors: a --device that matches nothing is a UsageError; no device, a driver that fails
// or a VkResult error is a Failure that names the work, the Vulkan call and the VkResult
// ("Vulkan error while creating a 1048576-byte buffer: vkAllocateMemory returned
// VK_ERROR_OUT_OF_DEVICE_MEMORY"); misuse of this API (wrong binding count, push constant
// size) is an InternalError. A moved-from Context may only be destroyed or assigned to.
#include <cstdint>
#include <functional>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "gpu/resources.h"

namespace fracaleido::gpu {

struct DeviceInfo {
  int index = 0;           // position in the Vulkan enumeration: what --device 0 names
  std::string name;        // "llvmpipe (LLVM 15.0.6, 256 bits)"
  std::string type;        // "discrete", "integrated", "virtual", "cpu" or "other"
  std::string apiVersion;  // "1.3.230"
  std::string driver;      // driver name and info, e.g. "llvmpipe Mesa 22.3.6 (LLVM 15.0.6)"
};

// Every physical device the Vulkan loader reports, in enumeration order. Failure when no
// Vulkan instance can be created (no loader or no driver).
std::vector<DeviceInfo> listDevices();

struct ContextOptions {
  // "" = automatic: a discrete GPU, else integrated, else virtual, else CPU (lavapipe).
  // Otherwise an index ("0") or a case-insensitive substring of the device name.
  std::string device;
  // VK_LAYER_KHRONOS_validation with a debug messenger. Also on when the environment has
  // FRACALEIDO_VULKAN_VALIDATION=1. When the layer is not installed, a warning goes to stderr
  // and the context is created without it.
  bool validation = false;
};

// Messages from the validation layer (also printed to stderr), counted by severity.
struct ValidationCounts {
  int errors = 0;
  int warnings = 0;
};

// Counters of work done through this context: timing-free evidence for tests (for example
// that a second frame created no pipelines) and for diagnostics.
struct ContextStats {
  uint64_t pipelinesCreated = 0;
  uint64_t submissions = 0;
  uint64_t dispatches = 0;
  // Bytes asked for by createImage (width * height * texelBytes) and createBuffer, over the context's
  // life: what a renderer allocates is checked against render/memory_budget.h with these.
  uint64_t imageBytesCreated = 0;
  uint64_t bufferBytesCreated = 0;
};

struct DeviceLimits {
  uint32_t maxPushConstantBytes = 0;   // 128 on lavapipe
  uint64_t maxStorageBufferBytes = 0;  // 128 MiB on lavapipe
  uint32_t maxImageDimension2D = 0;    // 16384 on lavapipe
  uint32_t maxWorkGroupCount[3] = {0, 0, 0};
  uint64_t maxMemoryAllocationBytes = 0;  // one allocation at most (Vulkan 1.1); 2 GiB on lavapipe
  // Sizes of the heap images are allocated from and of the one host-visible buffers are
  // (sharedHeap: the same heap, as on lavapipe and integrated GPUs). On a CPU device the host's
  // physical memory when that is larger: lavapipe (Mesa 22) reports a fixed 2 GiB heap but
  // backs every allocation with malloc, and a 7680x4320 frame (8 GB of images) renders.
  uint64_t imageHeapBytes = 0;
  uint64_t bufferHeapBytes = 0;
  bool sharedHeap = false;
  // Whether compute shaders have the subgroup arithmetic operations (subgroupAdd; lavapipe
  // does): the march's first part uses them to end a SIMD row's turns early (march.comp).
  bool subgroupArithmetic = false;
  // Whether they have the subgroup ballot operations (subgroupBroadcastFirst; lavapipe does):
  // with arithmetic, the march appends to its lists one atomic a SIMD row (march.comp).
  bool subgroupBallot = false;
};

class Context {
 public:
  explicit Context(const ContextOptions& options = {});
  ~Context();
  Context(Context&&) noexcept;
  Context& operator=(Context&&) noexcept;

  const DeviceInfo& device() const;
  const DeviceLimits& limits() const;
  bool validationEnabled() const;  // the layer was requested and is active
  ValidationCounts validationCounts() const;
  ContextStats stats() const;
  // On a CPU device the memory of each buffer and image is faulted in ahead, on a thread
  // (gpu/prefault.h). Waits for what is queued; returns the bytes done so far (0 on a GPU, or
  // where the kernel cannot). For tests and benchmarks: nothing else needs to wait.
  size_t finishPrefaulting();

  Buffer createBuffer(size_t bytes, BufferUsage usage);
  // RGBA32F (or RGBA16F), usable as a storage image and as a copy source; in the GENERAL layout.
  Image createImage(uint32_t width, uint32_t height, ImagePrecision precision = ImagePrecision::Float32);
  Pipeline createPipeline(const PipelineDesc& desc);
  // `count` >= 1 timestamp slots. Only when supportsTimestamps() (InternalError otherwise).
  TimestampPool createTimestampPool(uint32_t count);
  // The compute queue can write timestamps (timestampValidBits > 0); lavapipe can, at 1 ns.
  bool supportsTimestamps() const;
  // One resource per binding of `pipeline`, in binding order, of the matching kind.
  BindGroup createBindGroup(const Pipeline& pipeline, std::span<const Resource> resources);

  // Test hook (docs/errors.md, FRACALEIDO_INJECT_FAULT): the next submit() fails as if the
  // driver had returned VK_ERROR_DEVICE_LOST or VK_ERROR_OUT_OF_DEVICE_MEMORY, or the next
  // buffer or image allocation as if it were out of device memory. Through the same error path
  // (and message) as a real failure, so what the jobs do with one is what they do with the other.
  enum class Fault { DeviceLostAtSubmit, OutOfMemoryAtSubmit, OutOfMemoryAtAllocation };
  void injectFault(Fault fault);

  // Records commands with `record`, submits them to the queue and waits for them to finish
  // (a fence): one bounded piece of work. `what` names it in error messages.
  void submit(std::string_view what, const std::function<void(Commands&)>& record);

  struct Impl;

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace fracaleido::gpu
