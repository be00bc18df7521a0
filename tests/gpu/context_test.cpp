// The Vulkan context on the real driver (lavapipe here): devices, selection, validation,
// and the resource/command API on a tiny shader.
#include "gpu/context.h"

#include <sys/mman.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <sstream>
#include <string>

#include "core/errors.h"
#include "gpu/device_selection.h"
#include "gpu_test_support.h"

namespace fracaleido::gpu {
namespace {

using testing::GpuTest;

std::vector<uint32_t> compileGlsl(const std::string& name, const std::string& text) {
  return testing::sharedCompiler().compile({name, text, {}}).spirv;
}

// Writes (x, y, 0, 1) * scale to an image and x + y to a buffer, for a size.xy region.
const char* kFillShader = R"(#version 450
layout(local_size_x = 8, local_size_y = 8) in;
layout(std140, binding = 0) uniform Params { vec4 scale; };
layout(binding = 1, rgba32f) uniform writeonly image2D outImage;
layout(std430, binding = 2) writeonly buffer Values { vec4 values[]; };
layout(push_constant) uniform Push { ivec4 size; };
void main() {
  ivec2 p = ivec2(gl_GlobalInvocationID.xy);
  if (any(greaterThanEqual(p, size.xy))) return;
  imageStore(outImage, p, vec4(p, 0.0, 1.0) * scale);
  values[p.y * size.x + p.x] = vec4(float(p.x + p.y));
}
)";

const std::vector<BindingKind> kFillBindings = {BindingKind::UniformBuffer, BindingKind::StorageImage,
                                                BindingKind::StorageBuffer};

}  // namespace

TEST(GpuDevices, ListDevicesFindsLavapipe) {
  const std::vector<DeviceInfo> devices = listDevices();
  ASSERT_FALSE(devices.empty());
  const auto lavapipe = std::find_if(devices.begin(), devices.end(),
                                     [](const DeviceInfo& d) { return d.name.find("llvmpipe") != std::string::npos; });
  ASSERT_NE(lavapipe, devices.end()) << describeDevices(devices);
  EXPECT_EQ(lavapipe->type, "cpu");
  EXPECT_TRUE(lavapipe->apiVersion.starts_with("1.")) << lavapipe->apiVersion;
  EXPECT_NE(lavapipe->driver.find("llvmpipe"), std::string::npos) << lavapipe->driver;
  for (size_t i = 0; i < devices.size(); ++i) EXPECT_EQ(devices[i].index, static_cast<int>(i));
}

TEST_F(GpuTest, ValidationLayerIsActive) {
  // The brief of these tests: run with VK_LAYER_KHRONOS_validation on (Debian: vulkan-validationlayers).
  EXPECT_TRUE(context().validationEnabled());
}

TEST(GpuValidation, ErrorsAreCounted) {
  // A pipeline layout that contradicts its shader (binding 2 is a storage buffer there) is a
  // validation error; the counter must see it, or the zero checks of the other tests mean nothing.
  Context context(ContextOptions{.device = "", .validation = true});
  if (!context.validationEnabled()) GTEST_SKIP() << "VK_LAYER_KHRONOS_validation is not installed";
  const std::vector<uint32_t> spirv = compileGlsl("fill.comp", kFillShader);
  const std::vector<BindingKind> wrong = {BindingKind::UniformBuffer, BindingKind::StorageImage,
                                          BindingKind::UniformBuffer};
  std::cerr << "(a validation error is expected next)\n";
  const Pipeline pipeline = context.createPipeline({"fill.comp", spirv, wrong, sizeof(glm::ivec4)});
  EXPECT_GE(context.validationCounts().errors, 1);
}

TEST(GpuValidation, MissingLayerIsAWarningNotAnError) {
  // VK_LAYER_PATH replaces the loader's search path for explicit layers: nothing is found there.
  const char* previous = std::getenv("VK_LAYER_PATH");
  const std::string saved = previous ? previous : "";
  setenv("VK_LAYER_PATH", "/nonexistent-fracaleido-layers", 1);
  ::testing::internal::CaptureStderr();
  std::optional<Context> context;
  EXPECT_NO_THROW(context.emplace(ContextOptions{.device = "", .validation = true}));
  const std::string err = ::testing::internal::GetCapturedStderr();
  if (previous)
    setenv("VK_LAYER_PATH", saved.c_str(), 1);
  else
    unsetenv("VK_LAYER_PATH");
  ASSERT_TRUE(context.has_value());
  EXPECT_FALSE(context->validationEnabled());
  EXPECT_NE(err.find("VK_LAYER_KHRONOS_validation is not installed"), std::string::npos) << err;
}

TEST(GpuValidation, EnvironmentVariableTurnsItOn) {
  const char* previous = std::getenv("FRACALEIDO_VULKAN_VALIDATION");
  const std::optional<std::string> saved = previous ? std::optional<std::string>(previous) : std::nullopt;
  setenv("FRACALEIDO_VULKAN_VALIDATION", "1", 1);
  const Context on(ContextOptions{.device = "", .validation = false});
  setenv("FRACALEIDO_VULKAN_VALIDATION", "0", 1);
  const Context off(ContextOptions{.device = "", .validation = false});
  if (saved)
    setenv("FRACALEIDO_VULKAN_VALIDATION", saved->c_str(), 1);
  else
    unsetenv("FRACALEIDO_VULKAN_VALIDATION");
  EXPECT_TRUE(on.validationEnabled());
  EXPECT_FALSE(off.validationEnabled());
}

TEST_F(GpuTest, SelectsByIndexAndByNameSubstring) {
  const std::vector<DeviceInfo> devices = listDevices();
  const Context byIndex(ContextOptions{.device = "0", .validation = true});
  EXPECT_EQ(byIndex.device().index, 0);
  EXPECT_EQ(byIndex.device().name, devices[0].name);

  const Context byName(ContextOptions{.device = "LLVMPIPE", .validation = true});
  EXPECT_NE(byName.device().name.find("llvmpipe"), std::string::npos);
  EXPECT_EQ(byName.device().type, "cpu");
  EXPECT_EQ(byIndex.validationCounts().errors + byName.validationCounts().errors, 0);
}

TEST(GpuDevices, UnknownDeviceIsAUsageErrorNamingTheAvailableOnes) {
  const std::vector<DeviceInfo> devices = listDevices();
  const std::string expected =
      "fracaleido: error: --device: no Vulkan device matches 'foo' (available: " + describeDevices(devices) + ")";
  try {
    Context context(ContextOptions{.device = "foo"});
    FAIL() << "no UsageError";
  } catch (const UsageError& e) {
    EXPECT_EQ(std::string(e.what()), expected);
    EXPECT_EQ(e.flag(), "--device");
  }
  // The list names each device by its index and full name, as `devices` does.
  for (const DeviceInfo& d : devices)
    EXPECT_NE(expected.find(std::to_string(d.index) + ": " + d.name), std::string::npos) << expected;
  EXPECT_THROW(Context(ContextOptions{.device = std::to_string(devices.size())}), UsageError);
}

// The VmFlags line of the mapping in /proc/self/smaps that holds `address` ("" if none).
std::string vmFlagsOf(const void* address) {
  std::ifstream smaps("/proc/self/smaps");
  const auto where = reinterpret_cast<uintptr_t>(address);
  bool inside = false;
  for (std::string line; std::getline(smaps, line);) {
    uintptr_t from = 0, to = 0;
    char dash = 0;
    std::istringstream header(line);
    if (header >> std::hex >> from >> dash >> to && dash == '-') inside = from <= where && where < to;
    if (inside && line.starts_with("VmFlags:")) return line;
  }
  return "";
}

TEST_F(GpuTest, ACpuDevicesMemoryAsksForHugePages) {
  // lavapipe's device memory is malloc'd host memory; the context advises it MADV_HUGEPAGE
  // (gpu/resources.cpp prepareCpuDeviceMemory), which smaps shows as the "hg" flag of its mapping.
  if (!std::filesystem::exists("/sys/kernel/mm/transparent_hugepage/enabled"))
    GTEST_SKIP() << "this kernel has no transparent huge pages";
  ASSERT_EQ(context().device().type, "cpu") << "the tests run on lavapipe";
  Buffer buffer = context().createBuffer(size_t{32} << 20, BufferUsage::Storage);
  const std::string flags = vmFlagsOf(buffer.bytes().data() + (size_t{16} << 20));
  ASSERT_FALSE(flags.empty()) << "no mapping holds the buffer's memory";
  EXPECT_NE((flags + " ").find(" hg "), std::string::npos) << flags;
}

// Pages of [data, data + bytes) that are in memory, by mincore(2).
size_t residentPages(const std::byte* data, size_t bytes) {
  constexpr uintptr_t kPage = 4096;
  const uintptr_t first = (reinterpret_cast<uintptr_t>(data) + kPage - 1) & ~(kPage - 1);
  const uintptr_t end = (reinterpret_cast<uintptr_t>(data) + bytes) & ~(kPage - 1);
  std::vector<unsigned char> pages((end - first) / kPage);
  if (mincore(reinterpret_cast<void*>(first), end - first, pages.data()) != 0) return 0;
  return static_cast<size_t>(std::count_if(pages.begin(), pages.end(), [](unsigned char p) { return p & 1; }));
}

bool kernelPopulatesWrites() {
  constexpr int kPopulateWrite = 23;  // MADV_POPULATE_WRITE
  void* page = mmap(nullptr, 4096, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
  const bool works = page != MAP_FAILED && madvise(page, 4096, kPopulateWrite) == 0;
  if (page != MAP_FAILED) munmap(page, 4096);
  return works;
}

TEST_F(GpuTest, ACpuDevicesMemoryIsFaultedInAheadWithItsContentsKept) {
  // gpu/prefault.h: the context's thread faults every page in, without writing to any.
  ASSERT_EQ(context().device().type, "cpu") << "the tests run on lavapipe";
  constexpr size_t kBytes = size_t{24} << 20;
  Buffer buffer = context().createBuffer(kBytes, BufferUsage::Storage);
  if (!kernelPopulatesWrites()) GTEST_SKIP() << "this kernel has no MADV_POPULATE_WRITE (Linux 5.14)";
  const size_t populated = context().finishPrefaulting();
  EXPECT_GE(populated, kBytes - 4096);
  const size_t pages = kBytes / 4096;
  EXPECT_GE(residentPages(buffer.bytes().data(), kBytes), pages - 1);
  // Contents untouched: what is written before the faulting stays (a second buffer, written
  // at once, faulted in behind the writes).
  Buffer written = context().createBuffer(kBytes, BufferUsage::Storage);
  std::memset(written.bytes().data(), 0x5a, kBytes);
  context().finishPrefaulting();
  EXPECT_TRUE(
      std::all_of(written.bytes().begin(), written.bytes().end(), [](std::byte b) { return b == std::byte{0x5a}; }));
}

TEST_F(GpuTest, DispatchWritesImageAndBufferAndCopiesBack) {
  const glm::ivec4 size(13, 7, 0, 0);  // not a multiple of the 8x8 workgroup
  const std::vector<uint32_t> spirv = compileGlsl("fill.comp", kFillShader);
  const uint64_t pipelinesBefore = context().stats().pipelinesCreated;
  const Pipeline pipeline = context().createPipeline({"fill.comp", spirv, kFillBindings, sizeof(glm::ivec4)});
  EXPECT_EQ(pipeline.name(), "fill.comp");
  EXPECT_EQ(context().stats().pipelinesCreated, pipelinesBefore + 1);

  Buffer params = context().createBuffer(sizeof(glm::vec4), BufferUsage::Uniform);
  const glm::vec4 scale(2, 3, 1, 1);
  std::memcpy(params.bytes().data(), &scale, sizeof scale);
  const Image image = context().createImage(13, 7);
  EXPECT_EQ(image.byteSize(), 13u * 7u * 16u);
  const Buffer values = context().createBuffer(13 * 7 * sizeof(glm::vec4), BufferUsage::Storage);
  const Buffer readback = context().createBuffer(image.byteSize(), BufferUsage::Readback);
  const Resource resources[] = {&params, &image, &values};
  const BindGroup group = context().createBindGroup(pipeline, resources);

  const uint64_t submissionsBefore = context().stats().submissions;
  context().submit("test fill", [&](Commands& commands) {
    commands.dispatch(pipeline, group, {2, 1, 1}, size);
    commands.hostReadBarrier();
    commands.copyImageToBuffer(image, readback);
  });
  EXPECT_EQ(context().stats().submissions, submissionsBefore + 1);

  const auto* texels = reinterpret_cast<const glm::vec4*>(readback.bytes().data());
  const auto* sums = reinterpret_cast<const glm::vec4*>(values.bytes().data());
  for (int y = 0; y < 7; ++y)
    for (int x = 0; x < 13; ++x) {
      const size_t i = static_cast<size_t>(y * 13 + x);
      ASSERT_EQ(texels[i], glm::vec4(2.0f * float(x), 3.0f * float(y), 0, 1)) << x << "," << y;
      ASSERT_EQ(sums[i].x, float(x + y));
    }
}

TEST_F(GpuTest, UploadedTexelsReadBackExactly) {
  std::vector<glm::vec4> texels;
  for (int i = 0; i < 5 * 3; ++i) texels.emplace_back(float(i), -0.5f * float(i), 1e-30f, std::ldexp(1.0f, i));
  Buffer upload = context().createBuffer(texels.size() * sizeof(glm::vec4), BufferUsage::Upload);
  std::memcpy(upload.bytes().data(), texels.data(), upload.size());
  const Image image = context().createImage(5, 3);
  const Buffer readback = context().createBuffer(image.byteSize(), BufferUsage::Readback);
  context().submit("round trip", [&](Commands& commands) {
    commands.copyBufferToImage(upload, image);
    commands.copyImageToBuffer(image, readback);
  });
  EXPECT_EQ(std::memcmp(readback.bytes().data(), texels.data(), image.byteSize()), 0);
  // Only an Upload buffer of the image's size is a source.
  EXPECT_THROW(context().submit("bad upload", [&](Commands& c) { c.copyBufferToImage(readback, image); }),
               InternalError);
}

TEST_F(GpuTest, ABandOfRowsCopiesToAnOffsetInTheBuffer) {
  std::vector<glm::vec4> texels;
  for (int i = 0; i < 5 * 7; ++i) texels.emplace_back(float(i), 0.25f * float(i), -1, 1);
  Buffer upload = context().createBuffer(texels.size() * sizeof(glm::vec4), BufferUsage::Upload);
  std::memcpy(upload.bytes().data(), texels.data(), upload.size());
  const Image image = context().createImage(5, 7);
  // Room for two bands of 3 rows; rows 2..4 go into the second.
  Buffer band = context().createBuffer(2 * 3 * 5 * sizeof(glm::vec4), BufferUsage::Readback);
  std::memset(band.bytes().data(), 0, band.size());
  const size_t offset = 3 * 5 * sizeof(glm::vec4);
  context().submit("band", [&](Commands& commands) {
    commands.copyBufferToImage(upload, image);
    commands.copyImageRowsToBuffer(image, 2, 3, band, offset);
  });
  const auto* got = reinterpret_cast<const glm::vec4*>(band.bytes().data());
  for (size_t i = 0; i < 15; ++i) ASSERT_EQ(got[i], glm::vec4(0)) << "the first band is untouched";
  for (size_t i = 0; i < 15; ++i) ASSERT_EQ(got[15 + i], texels[2 * 5 + i]) << i;
  // Rows past the image, a buffer too small from the offset, an unaligned offset: misuse.
  const auto copy = [&](uint32_t first, uint32_t rows, size_t at) {
    context().submit("bad band", [&](Commands& c) { c.copyImageRowsToBuffer(image, first, rows, band, at); });
  };
  EXPECT_THROW(copy(5, 3, 0), InternalError);
  EXPECT_THROW(copy(0, 0, 0), InternalError);
  EXPECT_THROW(copy(0, 3, offset + 16), InternalError);
  EXPECT_THROW(copy(0, 1, 8), InternalError);
  EXPECT_NO_THROW(copy(4, 3, offset));
}

TEST_F(GpuTest, TimestampsBracketADispatch) {
  ASSERT_TRUE(context().supportsTimestamps());
  const std::vector<uint32_t> spirv = compileGlsl("fill.comp", kFillShader);
  const Pipeline pipeline = context().createPipeline({"fill.comp", spirv, kFillBindings, sizeof(glm::ivec4)});
  const Buffer params = context().createBuffer(sizeof(glm::vec4), BufferUsage::Uniform);
  const Image image = context().createImage(64, 64);
  const Buffer values = context().createBuffer(64 * 64 * sizeof(glm::vec4), BufferUsage::Storage);
  const Resource resources[] = {&params, &image, &values};
  const BindGroup group = context().createBindGroup(pipeline, resources);
  const TimestampPool pool = context().createTimestampPool(3);
  EXPECT_EQ(pool.count(), 3u);
  for (int run = 0; run < 2; ++run) {  // a pool is reused after a reset
    context().submit("timed fill", [&](Commands& commands) {
      commands.resetTimestamps(pool);
      commands.writeTimestamp(pool, 0);
      commands.dispatch(pipeline, group, {8, 8, 1}, glm::ivec4(64, 64, 0, 0));
      commands.writeTimestamp(pool, 1);
      commands.writeTimestamp(pool, 2);
    });
    const std::vector<double> ns = pool.readNanoseconds(0, 3);
    ASSERT_EQ(ns.size(), 3u);
    EXPECT_GT(ns[1], ns[0]) << "the dispatch takes time";
    EXPECT_LT(ns[1] - ns[0], 5e9) << "a 64x64 fill is not seconds";
    EXPECT_GE(ns[2], ns[1]);
  }
  EXPECT_THROW(pool.readNanoseconds(2, 2), InternalError);
  EXPECT_THROW(context().createTimestampPool(0), InternalError);
  EXPECT_THROW(context().submit("bad slot", [&](Commands& c) { c.writeTimestamp(pool, 3); }), InternalError);
}

TEST_F(GpuTest, MisuseIsAnInternalError) {
  const std::vector<uint32_t> spirv = compileGlsl("fill.comp", kFillShader);
  EXPECT_THROW(context().createPipeline({"fill.comp", spirv, kFillBindings, 256}), InternalError);  // > 128 bytes
  EXPECT_THROW(context().createPipeline({"fill.comp", {}, kFillBindings, 16}), InternalError);
  const Pipeline pipeline = context().createPipeline({"fill.comp", spirv, kFillBindings, sizeof(glm::ivec4)});
  const Buffer params = context().createBuffer(16, BufferUsage::Uniform);
  const Image image = context().createImage(4, 4);
  const Resource tooFew[] = {&params, &image};
  EXPECT_THROW(context().createBindGroup(pipeline, tooFew), InternalError);
  const Resource wrongKind[] = {&params, &params, &params};
  EXPECT_THROW(context().createBindGroup(pipeline, wrongKind), InternalError);

  const Buffer values = context().createBuffer(16 * 16, BufferUsage::Storage);
  const Resource resources[] = {&params, &image, &values};
  const BindGroup group = context().createBindGroup(pipeline, resources);
  const int wrongPush = 0;  // 4 bytes where the pipeline takes 16
  EXPECT_THROW(context().submit("bad push",
                                [&](Commands& c) {
                                  c.dispatch(pipeline, group, {1, 1, 1}, wrongPush);
                                }),
               InternalError);
  // A small storage buffer is not a readback target.
  EXPECT_THROW(context().submit("bad copy", [&](Commands& c) { c.copyImageToBuffer(image, values); }), InternalError);
  // The context still works after a recording that threw.
  context().submit("good", [&](Commands& c) { c.dispatch(pipeline, group, {1, 1, 1}, glm::ivec4(4, 4, 0, 0)); });
}

TEST_F(GpuTest, ImageLargerThanTheDeviceAllowsIsAFailure) {
  const uint32_t tooBig = context().limits().maxImageDimension2D + 1;
  EXPECT_THROW(context().createImage(tooBig, 1), Failure);
  EXPECT_THROW(context().createImage(0, 1), Failure);
}

TEST_F(GpuTest, MemoryLimitsAreRead) {
  const DeviceLimits& limits = context().limits();
  // Vulkan guarantees at least 1 GiB per allocation; lavapipe allows 2 GiB.
  EXPECT_GE(limits.maxMemoryAllocationBytes, uint64_t{1} << 30);
  EXPECT_GT(limits.imageHeapBytes, 0u);
  EXPECT_GT(limits.bufferHeapBytes, 0u);
  if (context().device().type == "cpu") {
    // lavapipe: one heap for everything, at least the 2 GiB it reports (the host's memory when larger).
    EXPECT_TRUE(limits.sharedHeap);
    EXPECT_GE(limits.imageHeapBytes, uint64_t{2} << 30);
  }
}

TEST(GpuErrors, VulkanErrorIsAFailureNamingTheCallAndTheResult) {
  // No validation here: the layer would (rightly) flag the oversized allocation itself. The
  // suite runs with FRACALEIDO_VULKAN_VALIDATION=1, which forces the layer on: lift it here.
  const char* forced = std::getenv("FRACALEIDO_VULKAN_VALIDATION");
  const std::optional<std::string> saved = forced ? std::optional<std::string>(forced) : std::nullopt;
  ::unsetenv("FRACALEIDO_VULKAN_VALIDATION");
  Context context(ContextOptions{.device = "", .validation = false});
  if (saved) ::setenv("FRACALEIDO_VULKAN_VALIDATION", saved->c_str(), 1);
  ASSERT_FALSE(context.validationEnabled());
  try {
    context.createBuffer(size_t{1} << 50, BufferUsage::Storage);  // a petabyte
    FAIL() << "a 1 PiB buffer was created";
  } catch (const Failure& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("Vulkan error while creating a 1125899906842624-byte buffer: vk"), std::string::npos)
        << message;
    EXPECT_NE(message.find("returned VK_ERROR_OUT_OF_"), std::string::npos) << message;
    std::cout << "  " << message << "\n";
  }
}

}  // namespace fracaleido::gpu
