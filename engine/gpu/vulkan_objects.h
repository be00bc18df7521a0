#pragma once
// Internal to engine/gpu: the vk::raii objects behind the public PIMPL classes, and the one
// place that turns vulkan.hpp's exceptions into Fracaleido's error kinds. Only engine/gpu/*.cpp
// include this (vulkan_raii.hpp is slow to compile, so few translation units do).
//
// We link the Vulkan loader, so vulkan.hpp is given vkGetInstanceProcAddr directly instead of
// dlopen-ing the loader at run time: a missing loader is a link error, not a late surprise.
#define VULKAN_HPP_ENABLE_DYNAMIC_LOADER_TOOL 0
#include <vulkan/vulkan_raii.hpp>

#include <atomic>
#include <initializer_list>
#include <optional>
#include <string>
#include <string_view>

#include "core/errors.h"
#include "gpu/context.h"
#include "gpu/prefault.h"

namespace fracaleido::gpu {

// "VK_ERROR_OUT_OF_DEVICE_MEMORY" for vk::Result::eErrorOutOfDeviceMemory.
std::string resultName(vk::Result result);

// vulkan.hpp reports every failing VkResult as a vk::SystemError whose what() is
// "vkCreateBuffer: ErrorOutOfDeviceMemory". This turns it into
// Failure("Vulkan error while WHAT: vkCreateBuffer returned VK_ERROR_OUT_OF_DEVICE_MEMORY").
[[noreturn]] void throwFailure(std::string_view what, const vk::SystemError& error);

// Runs body() with Vulkan errors translated: the niagara VK_CHECK, once per public entry point
// instead of once per call (vulkan.hpp already checks every call and names it).
template <class Body>
auto guarded(std::string_view what, Body&& body) -> decltype(body()) {
  try {
    return body();
  } catch (const vk::SystemError& error) {
    throwFailure(what, error);
  } catch (const vk::LogicError& error) {
    throw InternalError("Vulkan misuse while " + std::string(what) + ": " + error.what());
  }
}

// The index of a memory type allowed by `typeBits` that has all of `required`, preferring
// one that also has `preferred`. Failure when there is none.
uint32_t findMemoryType(const vk::PhysicalDeviceMemoryProperties& memory, uint32_t typeBits,
                        vk::MemoryPropertyFlags required, vk::MemoryPropertyFlags preferred);

struct Buffer::Impl {
  // Declaration order = reverse destruction order: the buffer goes before its memory.
  vk::raii::DeviceMemory memory;
  vk::raii::Buffer buffer;
  std::byte* mapped = nullptr;
  size_t size = 0;
  BufferUsage usage = BufferUsage::Storage;
};

struct Image::Impl {
  vk::raii::DeviceMemory memory;
  vk::raii::Image image;
  vk::raii::ImageView view;
  uint32_t width = 0;
  uint32_t height = 0;
  ImagePrecision precision = ImagePrecision::Float32;
};

struct Pipeline::Impl {
  std::string name;
  std::vector<BindingKind> bindings;
  uint32_t pushConstantBytes = 0;
  vk::raii::DescriptorSetLayout setLayout;
  vk::raii::PipelineLayout layout;
  vk::raii::Pipeline pipeline;
};

struct BindGroup::Impl {
  const Pipeline::Impl* pipeline = nullptr;  // the layout the set was allocated for
  vk::raii::DescriptorPool pool;             // one small pool per group: one owner, freed together
  vk::raii::DescriptorSet set;
};

struct TimestampPool::Impl {
  vk::raii::QueryPool pool;
  uint32_t count = 0;
  double nanosecondsPerTick = 1;      // VkPhysicalDeviceLimits::timestampPeriod
  uint64_t validMask = ~uint64_t{0};  // timestampValidBits of the queue family
};

struct Commands::Impl {
  const vk::raii::CommandBuffer& commandBuffer;
  const DeviceLimits& limits;
  ContextStats& stats;
};

struct Context::Impl {
  // Declaration order is creation order; members are destroyed in reverse.
  vk::raii::Context loader{vkGetInstanceProcAddr};
  vk::raii::Instance instance{nullptr};
  std::atomic<int> validationErrors{0};  // written by the debug messenger callback
  std::atomic<int> validationWarnings{0};
  bool validationEnabled = false;
  vk::raii::DebugUtilsMessengerEXT messenger{nullptr};
  vk::raii::PhysicalDevice physicalDevice{nullptr};
  DeviceInfo info;
  DeviceLimits limits;
  vk::PhysicalDeviceMemoryProperties memory;
  uint32_t queueFamily = 0;
  uint32_t timestampValidBits = 0;  // of queueFamily; 0 = no timestamps
  double timestampPeriod = 1;       // nanoseconds per tick
  vk::raii::Device device{nullptr};
  vk::raii::Queue queue{nullptr};
  vk::raii::CommandPool commandPool{nullptr};
  vk::raii::CommandBuffer commandBuffer{nullptr};  // reused: submit() waits before returning
  vk::raii::Fence fence{nullptr};
  ContextStats stats;
  std::optional<Context::Fault> injectedFault;  // Context::injectFault: armed until it fires
  // Last, so that it stops first: CPU devices' memory faulted in ahead (prefault.h).
  Prefaulter prefaulter;

  // Throws the injected fault if one of `kinds` is armed (and disarms it).
  void fireInjectedFault(std::initializer_list<Context::Fault> kinds, const char* call);
  // Records with `record`, submits, waits for the fence.
  void submit(const std::function<void(const vk::raii::CommandBuffer&)>& record);
};

}  // namespace fracaleido::gpu
