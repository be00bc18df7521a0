// Instance, device choice, validation messages, queue submission.
#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <iostream>
#include <optional>
#include <utility>

#include <unistd.h>

#include "gpu/device_selection.h"
#include "gpu/vulkan_objects.h"

namespace fracaleido::gpu {
namespace {

constexpr const char* kValidationLayer = "VK_LAYER_KHRONOS_validation";
constexpr uint32_t kMinimumApiVersion = VK_API_VERSION_1_2;

std::string versionString(uint32_t version) {
  return std::to_string(VK_API_VERSION_MAJOR(version)) + "." + std::to_string(VK_API_VERSION_MINOR(version)) + "." +
         std::to_string(VK_API_VERSION_PATCH(version));
}

std::string typeName(vk::PhysicalDeviceType type) {
  switch (type) {
    case vk::PhysicalDeviceType::eDiscreteGpu:
      return "discrete";
    case vk::PhysicalDeviceType::eIntegratedGpu:
      return "integrated";
    case vk::PhysicalDeviceType::eVirtualGpu:
      return "virtual";
    case vk::PhysicalDeviceType::eCpu:
      return "cpu";
    default:
      return "other";
  }
}

DeviceInfo describe(const vk::raii::PhysicalDevice& device, int index) {
  const vk::PhysicalDeviceProperties props = device.getProperties();
  DeviceInfo info;
  info.index = index;
  info.name = std::string(props.deviceName.data());
  info.type = typeName(props.deviceType);
  info.apiVersion = versionString(props.apiVersion);
  // Driver properties are core in 1.2; older devices only have an opaque version number.
  if (props.apiVersion >= VK_API_VERSION_1_2) {
    const auto chain = device.getProperties2<vk::PhysicalDeviceProperties2, vk::PhysicalDeviceDriverProperties>();
    const auto& driver = chain.get<vk::PhysicalDeviceDriverProperties>();
    info.driver = std::string(driver.driverName.data()) + " " + std::string(driver.driverInfo.data());
  } else {
    info.driver = "driver version " + std::to_string(props.driverVersion);
  }
  return info;
}

std::optional<uint32_t> computeQueueFamily(const vk::raii::PhysicalDevice& device) {
  const auto families = device.getQueueFamilyProperties();
  for (uint32_t i = 0; i < families.size(); ++i)
    if (families[i].queueFlags & vk::QueueFlagBits::eCompute) return i;
  return std::nullopt;
}

bool suitable(const vk::raii::PhysicalDevice& device) {
  return device.getProperties().apiVersion >= kMinimumApiVersion && computeQueueFamily(device).has_value();
}

bool validationFromEnvironment() {
  const char* value = std::getenv("FRACALEIDO_VULKAN_VALIDATION");
  return value != nullptr && std::string_view(value) == "1";
}

bool layerInstalled(const vk::raii::Context& loader, std::string_view name) {
  const auto layers = loader.enumerateInstanceLayerProperties();
  return std::any_of(layers.begin(), layers.end(), [&](const vk::LayerProperties& layer) {
    return std::string_view(layer.layerName.data()) == name;
  });
}

// The loader's note for each driver that gpu/driver_filter.h had it skip: what we asked for,
// not a problem to report.
bool isSkippedDriverNote(VkDebugUtilsMessageTypeFlagsEXT types, const VkDebugUtilsMessengerCallbackDataEXT* data) {
  return (types & VK_DEBUG_UTILS_MESSAGE_TYPE_GENERAL_BIT_EXT) != 0 && data != nullptr && data->pMessage != nullptr &&
         std::string_view(data->pMessage).find("disabled by env var 'VK_LOADER_DRIVERS_DISABLE'") !=
             std::string_view::npos;
}

// The debug messenger callback: print every warning and error, count them in the Impl.
VKAPI_ATTR VkBool32 VKAPI_CALL onValidationMessage(VkDebugUtilsMessageSeverityFlagBitsEXT severity,
                                                   VkDebugUtilsMessageTypeFlagsEXT types,
                                                   const VkDebugUtilsMessengerCallbackDataEXT* data, void* user) {
  if (isSkippedDriverNote(types, data)) return VK_FALSE;
  auto& impl = *static_cast<Context::Impl*>(user);
  const bool error = (severity & VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT) != 0;
  (error ? impl.validationErrors : impl.validationWarnings).fetch_add(1);
  std::cerr << "vulkan validation " << (error ? "error" : "warning") << ": "
            << (data != nullptr && data->pMessage != nullptr ? data->pMessage : "(no message)") << "\n";
  return VK_FALSE;  // never abort the call that triggered the message
}

vk::DebugUtilsMessengerCreateInfoEXT messengerInfo(Context::Impl& impl) {
  using Severity = vk::DebugUtilsMessageSeverityFlagBitsEXT;
  using Type = vk::DebugUtilsMessageTypeFlagBitsEXT;
  return vk::DebugUtilsMessengerCreateInfoEXT({}, Severity::eWarning | Severity::eError,
                                              Type::eGeneral | Type::eValidation | Type::ePerformance,
                                              &onValidationMessage, &impl);
}

vk::raii::Instance createInstance(const vk::raii::Context& loader, Context::Impl* validation) {
  // Ask for the newest version both we and the loader know; devices report their own.
  const uint32_t apiVersion = std::min(loader.enumerateInstanceVersion(), VK_API_VERSION_1_3);
  const vk::ApplicationInfo app("fracaleido", 1, "fracaleido", 1, apiVersion);
  std::vector<const char*> layers, extensions;
  vk::DebugUtilsMessengerCreateInfoEXT messenger;
  if (validation != nullptr) {
    layers.push_back(kValidationLayer);
    extensions.push_back(VK_EXT_DEBUG_UTILS_EXTENSION_NAME);
    messenger = messengerInfo(*validation);  // also reports on instance creation itself
  }
  vk::InstanceCreateInfo info({}, &app, layers, extensions);
  if (validation != nullptr) info.pNext = &messenger;
  return vk::raii::Instance(loader, info);
}

uint64_t physicalMemoryBytes() {
  const long pages = ::sysconf(_SC_PHYS_PAGES), pageSize = ::sysconf(_SC_PAGESIZE);
  return pages > 0 && pageSize > 0 ? static_cast<uint64_t>(pages) * static_cast<uint64_t>(pageSize) : 0;
}

DeviceLimits limitsOf(const vk::raii::PhysicalDevice& device) {
  const auto chain = device.getProperties2<vk::PhysicalDeviceProperties2, vk::PhysicalDeviceMaintenance3Properties,
                                           vk::PhysicalDeviceSubgroupProperties>();
  const vk::PhysicalDeviceProperties& properties = chain.get<vk::PhysicalDeviceProperties2>().properties;
  const vk::PhysicalDeviceLimits& l = properties.limits;
  DeviceLimits limits;
  limits.maxMemoryAllocationBytes = chain.get<vk::PhysicalDeviceMaintenance3Properties>().maxMemoryAllocationSize;
  const vk::PhysicalDeviceSubgroupProperties& subgroups = chain.get<vk::PhysicalDeviceSubgroupProperties>();
  const bool computeSubgroups = static_cast<bool>(subgroups.supportedStages & vk::ShaderStageFlagBits::eCompute);
  limits.subgroupArithmetic =
      computeSubgroups && (subgroups.supportedOperations & vk::SubgroupFeatureFlagBits::eArithmetic);
  limits.subgroupBallot = computeSubgroups && (subgroups.supportedOperations & vk::SubgroupFeatureFlagBits::eBallot);
  // The memory types Context::createImage and createBuffer pick (any type bits: the real ones
  // are known only once an object exists).
  const vk::PhysicalDeviceMemoryProperties memory = device.getMemoryProperties();
  const uint32_t imageHeap =
      memory.memoryTypes[findMemoryType(memory, ~0u, {}, vk::MemoryPropertyFlagBits::eDeviceLocal)].heapIndex;
  const uint32_t bufferHeap =
      memory
          .memoryTypes[findMemoryType(
              memory, ~0u, vk::MemoryPropertyFlagBits::eHostVisible | vk::MemoryPropertyFlagBits::eHostCoherent, {})]
          .heapIndex;
  const bool cpu = properties.deviceType == vk::PhysicalDeviceType::eCpu;
  const auto heapBytes = [&](uint32_t heap) {
    const uint64_t reported = memory.memoryHeaps[heap].size;
    return cpu ? std::max(reported, physicalMemoryBytes()) : reported;
  };
  limits.imageHeapBytes = heapBytes(imageHeap);
  limits.bufferHeapBytes = heapBytes(bufferHeap);
  limits.sharedHeap = imageHeap == bufferHeap;
  limits.maxPushConstantBytes = l.maxPushConstantsSize;
  limits.maxStorageBufferBytes = l.maxStorageBufferRange;
  limits.maxImageDimension2D = l.maxImageDimension2D;
  for (int i = 0; i < 3; ++i) limits.maxWorkGroupCount[i] = l.maxComputeWorkGroupCount[static_cast<size_t>(i)];
  return limits;
}

// Picks the physical device `request` names (see device_selection.h) and checks it can run us.
size_t choosePhysicalDevice(const vk::raii::PhysicalDevices& devices, const std::vector<DeviceInfo>& infos,
                            std::string_view request) {
  if (!request.empty()) {
    const size_t chosen = selectDevice(infos, request);
    if (!suitable(devices[chosen]))
      throw Failure("Vulkan device " + describeDevices(std::span(&infos[chosen], 1)) + " (Vulkan " +
                    infos[chosen].apiVersion + ") cannot be used: Fracaleido needs Vulkan 1.2 with a compute queue");
    return chosen;
  }
  std::vector<DeviceInfo> usable;
  for (size_t i = 0; i < devices.size(); ++i)
    if (suitable(devices[i])) usable.push_back(infos[i]);
  if (usable.empty() && !infos.empty())
    throw Failure("no Vulkan device supports Vulkan 1.2 with a compute queue (found: " + describeDevices(infos) + ")");
  return static_cast<size_t>(usable[selectDevice(usable, "")].index);
}

}  // namespace

std::string resultName(vk::Result result) {
  // vk::to_string gives "ErrorOutOfDeviceMemory"; the C name is VK_ + upper snake case, with a
  // break only where a capital follows a lower-case letter or digit ("...KHR" stays "_KHR").
  const std::string camel = vk::to_string(result);
  std::string name = "VK_";
  for (size_t i = 0; i < camel.size(); ++i) {
    const auto c = static_cast<unsigned char>(camel[i]);
    if (i > 0 && std::isupper(c) != 0) {
      const auto previous = static_cast<unsigned char>(camel[i - 1]);
      if (std::islower(previous) != 0 || std::isdigit(previous) != 0) name += '_';
    }
    name += static_cast<char>(std::toupper(c));
  }
  return name;
}

void throwFailure(std::string_view what, const vk::SystemError& error) {
  // what() is "CALL: ResultName"; keep the call, spell the result the way the spec does.
  std::string call = error.what();
  const std::string suffix = ": " + error.code().message();
  if (call.size() > suffix.size() && call.ends_with(suffix)) call.resize(call.size() - suffix.size());
  throw Failure("Vulkan error while " + std::string(what) + ": " + call + " returned " +
                resultName(static_cast<vk::Result>(error.code().value())));
}

uint32_t findMemoryType(const vk::PhysicalDeviceMemoryProperties& memory, uint32_t typeBits,
                        vk::MemoryPropertyFlags required, vk::MemoryPropertyFlags preferred) {
  std::optional<uint32_t> fallback;
  for (uint32_t i = 0; i < memory.memoryTypeCount; ++i) {
    if ((typeBits & (1u << i)) == 0) continue;
    const vk::MemoryPropertyFlags flags = memory.memoryTypes[i].propertyFlags;
    if ((flags & required) != required) continue;
    if ((flags & preferred) == preferred) return i;
    if (!fallback) fallback = i;
  }
  if (!fallback) throw Failure("Vulkan device has no memory type with the properties " + vk::to_string(required));
  return *fallback;
}

std::vector<DeviceInfo> listDevices() {
  return guarded("listing Vulkan devices", [] {
    const vk::raii::Context loader(vkGetInstanceProcAddr);
    const vk::raii::Instance instance = createInstance(loader, nullptr);
    const vk::raii::PhysicalDevices devices(instance);
    std::vector<DeviceInfo> infos;
    for (size_t i = 0; i < devices.size(); ++i) infos.push_back(describe(devices[i], static_cast<int>(i)));
    return infos;
  });
}

void Context::Impl::fireInjectedFault(std::initializer_list<Context::Fault> kinds, const char* call) {
  if (!injectedFault || std::find(kinds.begin(), kinds.end(), *injectedFault) == kinds.end()) return;
  const Context::Fault fault = *std::exchange(injectedFault, std::nullopt);
  if (fault == Context::Fault::DeviceLostAtSubmit) throw vk::DeviceLostError(call);
  throw vk::OutOfDeviceMemoryError(call);
}

void Context::Impl::submit(const std::function<void(const vk::raii::CommandBuffer&)>& record) {
  commandBuffer.reset();
  commandBuffer.begin(vk::CommandBufferBeginInfo(vk::CommandBufferUsageFlagBits::eOneTimeSubmit));
  record(commandBuffer);
  commandBuffer.end();
  fireInjectedFault({Context::Fault::DeviceLostAtSubmit, Context::Fault::OutOfMemoryAtSubmit}, "vkQueueSubmit");
  const vk::CommandBuffer handle = *commandBuffer;
  queue.submit(vk::SubmitInfo({}, {}, handle), *fence);
  ++stats.submissions;
  // No timeout: each submission is bounded by its caller (the renderer tiles big frames).
  while (device.waitForFences(*fence, VK_TRUE, UINT64_MAX) == vk::Result::eTimeout) {
  }
  device.resetFences(*fence);
}

Context::Context(const ContextOptions& options) : impl_(std::make_unique<Impl>()) {
  Impl& impl = *impl_;
  guarded("creating the Vulkan context", [&] {
    bool validation = options.validation || validationFromEnvironment();
    if (validation && !layerInstalled(impl.loader, kValidationLayer)) {
      std::cerr << "fracaleido: warning: Vulkan validation was requested but " << kValidationLayer
                << " is not installed (Debian: vulkan-validationlayers); continuing without it\n";
      validation = false;
    }
    impl.instance = createInstance(impl.loader, validation ? &impl : nullptr);
    if (validation) {
      impl.messenger = vk::raii::DebugUtilsMessengerEXT(impl.instance, messengerInfo(impl));
      impl.validationEnabled = true;
    }

    vk::raii::PhysicalDevices devices(impl.instance);
    std::vector<DeviceInfo> infos;
    for (size_t i = 0; i < devices.size(); ++i) infos.push_back(describe(devices[i], static_cast<int>(i)));
    const size_t chosen = choosePhysicalDevice(devices, infos, options.device);
    impl.physicalDevice = std::move(devices[chosen]);
    impl.info = infos[chosen];
    impl.limits = limitsOf(impl.physicalDevice);
    impl.memory = impl.physicalDevice.getMemoryProperties();
    impl.queueFamily = *computeQueueFamily(impl.physicalDevice);
    impl.timestampValidBits = impl.physicalDevice.getQueueFamilyProperties()[impl.queueFamily].timestampValidBits;
    impl.timestampPeriod = impl.physicalDevice.getProperties().limits.timestampPeriod;

    const float priority = 1.0f;
    const vk::DeviceQueueCreateInfo queueInfo({}, impl.queueFamily, 1, &priority);
    impl.device = vk::raii::Device(impl.physicalDevice, vk::DeviceCreateInfo({}, queueInfo));
    impl.queue = impl.device.getQueue(impl.queueFamily, 0);
    impl.commandPool = vk::raii::CommandPool(
        impl.device, vk::CommandPoolCreateInfo(vk::CommandPoolCreateFlagBits::eResetCommandBuffer, impl.queueFamily));
    vk::raii::CommandBuffers buffers(
        impl.device, vk::CommandBufferAllocateInfo(*impl.commandPool, vk::CommandBufferLevel::ePrimary, 1));
    impl.commandBuffer = std::move(buffers.front());
    impl.fence = vk::raii::Fence(impl.device, vk::FenceCreateInfo());
  });
}

Context::~Context() {
  // Let queued work finish before the handles go (submit() always waits, so this is cheap).
  // A lost device cannot be helped here: destruction goes on.
  if (impl_ && *impl_->device) {
    try {
      impl_->device.waitIdle();
    } catch (const vk::SystemError&) {
    }
  }
}
Context::Context(Context&&) noexcept = default;
Context& Context::operator=(Context&&) noexcept = default;

const DeviceInfo& Context::device() const { return impl_->info; }
const DeviceLimits& Context::limits() const { return impl_->limits; }
bool Context::validationEnabled() const { return impl_->validationEnabled; }
ValidationCounts Context::validationCounts() const {
  return {impl_->validationErrors.load(), impl_->validationWarnings.load()};
}
ContextStats Context::stats() const { return impl_->stats; }
size_t Context::finishPrefaulting() {
  impl_->prefaulter.wait();
  return impl_->prefaulter.populatedBytes();
}
bool Context::supportsTimestamps() const { return impl_->timestampValidBits > 0; }

void Context::injectFault(Fault fault) { impl_->injectedFault = fault; }

void Context::submit(std::string_view what, const std::function<void(Commands&)>& record) {
  guarded(what, [&] {
    impl_->submit([&](const vk::raii::CommandBuffer& commandBuffer) {
      Commands::Impl commandsImpl{commandBuffer, impl_->limits, impl_->stats};
      Commands commands(commandsImpl);
      record(commands);
    });
  });
}

}  // namespace fracaleido::gpu
