// Failures of the device while working, and frames the device cannot hold. The faults are
// injected with the FRACALEIDO_INJECT_FAULT test hook (engine/render/fault_injection.h), which
// makes the driver's call fail through the same error path as a real VK_ERROR_DEVICE_LOST or
// VK_ERROR_OUT_OF_DEVICE_MEMORY.
#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include <fstream>
#include <set>
#include <vector>

#include "run_command.h"

namespace fracaleido::testing {
namespace {

namespace fs = std::filesystem;

const std::string kTiny = std::string(FRACALEIDO_TEST_DATA) + "/cli/fixtures/tiny.yaml";

std::set<std::string> fileNames(const fs::path& dir) {
  std::set<std::string> names;
  for (const fs::directory_entry& entry : fs::directory_iterator(dir)) names.insert(entry.path().filename().string());
  return names;
}

// Every channel of every pixel, or nothing when the file does not read back.
std::vector<float> readPixels(const fs::path& path, int& width, int& height) {
  auto in = OIIO::ImageInput::open(path.string());
  if (!in) return {};
  const OIIO::ImageSpec& spec = in->spec();
  width = spec.width;
  height = spec.height;
  std::vector<float> all(spec.image_pixels() * size_t(spec.nchannels));
  if (!in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, all.data())) return {};
  return all;
}

std::string quoted(const fs::path& path) { return "'" + path.string() + "'"; }

}  // namespace

TEST(Faults, DeviceLostMidSequenceKeepsTheFinishedFramesAndExitsOne) {
  TempDir faulty, clean;
  const CommandResult lost = runFracaleido("render " + kTiny + " --frames 0-5 -o " + quoted(faulty / "f_####.exr"),
                                           "FRACALEIDO_INJECT_FAULT=device_lost@frame:3");
  EXPECT_EQ(lost.exitCode, 1) << lost.err;
  EXPECT_EQ(lost.err,
            "fracaleido: error: frame 3: Vulkan error while marching tile 0,0: vkQueueSubmit returned "
            "VK_ERROR_DEVICE_LOST; frames 0-2 are complete (render again with --resume for the rest)\n");
  // Frames 0-2 and nothing else: no frame 3, no temporary file.
  EXPECT_EQ(fileNames(faulty.path()), (std::set<std::string>{"f_0000.exr", "f_0001.exr", "f_0002.exr"}));

  // What was kept is whole: each frame is the one a clean render gives, pixel for pixel.
  const CommandResult reference = runFracaleido("render " + kTiny + " --frames 0-2 -o " + quoted(clean / "f_####.exr"));
  ASSERT_EQ(reference.exitCode, 0) << reference.err;
  for (const char* name : {"f_0000.exr", "f_0001.exr", "f_0002.exr"}) {
    int w = 0, h = 0, cw = 0, ch = 0;
    const std::vector<float> kept = readPixels(faulty / name, w, h);
    const std::vector<float> expected = readPixels(clean / name, cw, ch);
    EXPECT_EQ(w, 64) << name;
    EXPECT_EQ(h, 36) << name;
    ASSERT_FALSE(kept.empty()) << name << " does not read back";
    EXPECT_EQ(kept, expected) << name;
  }

  // And the advice works: --resume renders the frames that are missing.
  const CommandResult resumed =
      runFracaleido("render " + kTiny + " --frames 0-5 --resume -o " + quoted(faulty / "f_####.exr"));
  EXPECT_EQ(resumed.exitCode, 0) << resumed.err;
  EXPECT_EQ(fileCount(faulty.path()), 6u);
}

TEST(Faults, DeviceLostAtTheFirstFrameLeavesNothing) {
  TempDir dir;
  const CommandResult lost = runFracaleido("render " + kTiny + " --frames 0-2 -o " + quoted(dir / "f_####.png"),
                                           "FRACALEIDO_INJECT_FAULT=device_lost@frame:0");
  EXPECT_EQ(lost.exitCode, 1);
  EXPECT_EQ(lost.err,
            "fracaleido: error: frame 0: Vulkan error while marching tile 0,0: vkQueueSubmit returned "
            "VK_ERROR_DEVICE_LOST; no frame was complete\n");
  EXPECT_EQ(fileCount(dir.path()), 0u);
}

TEST(Faults, DeviceLostInAVideoLeavesNoVideo) {
  TempDir dir;
  const CommandResult lost = runFracaleido("render " + kTiny + " --frames 0-5 -o " + quoted(dir / "film.mp4"),
                                           "FRACALEIDO_INJECT_FAULT=device_lost@frame:2");
  EXPECT_EQ(lost.exitCode, 1);
  EXPECT_EQ(lost.err,
            "fracaleido: error: frame 2: Vulkan error while marching tile 0,0: vkQueueSubmit returned "
            "VK_ERROR_DEVICE_LOST; the video was not written\n");
  EXPECT_EQ(fileCount(dir.path()), 0u) << "a video missing its end, or its temporary file, was left";
}

TEST(Faults, OutOfDeviceMemoryEndsWithExitOneAndWritesNothing) {
  TempDir dir;
  const CommandResult atAllocation = runFracaleido("still " + kTiny + " --time 0 -o " + quoted(dir / "a.exr"),
                                                   "FRACALEIDO_INJECT_FAULT=out_of_memory@allocation");
  EXPECT_EQ(atAllocation.exitCode, 1);
  EXPECT_TRUE(atAllocation.err.starts_with("fracaleido: error: Vulkan error while creating a ")) << atAllocation.err;
  EXPECT_TRUE(atAllocation.err.ends_with(": vkAllocateMemory returned VK_ERROR_OUT_OF_DEVICE_MEMORY\n"))
      << atAllocation.err;
  const CommandResult whileRendering = runFracaleido("render " + kTiny + " --frames 0-1 -o " + quoted(dir / "f_##.exr"),
                                                     "FRACALEIDO_INJECT_FAULT=out_of_memory@frame:1");
  EXPECT_EQ(whileRendering.exitCode, 1);
  EXPECT_EQ(whileRendering.err,
            "fracaleido: error: frame 1: Vulkan error while marching tile 0,0: vkQueueSubmit returned "
            "VK_ERROR_OUT_OF_DEVICE_MEMORY; frame 0 is complete (render again with --resume for the rest)\n");
  EXPECT_EQ(fileNames(dir.path()), (std::set<std::string>{"f_00.exr"}));
}

TEST(Faults, AMistypedHookIsRefused) {
  TempDir dir;
  const CommandResult result = runFracaleido("still " + kTiny + " --time 0 -o " + quoted(dir / "a.png"),
                                             "FRACALEIDO_INJECT_FAULT=device_lost@3");
  EXPECT_EQ(result.exitCode, 2);
  EXPECT_EQ(result.err,
            "fracaleido: error: FRACALEIDO_INJECT_FAULT: expected device_lost@frame:N, out_of_memory@frame:N or "
            "out_of_memory@allocation, got 'device_lost@3'\n");
  EXPECT_EQ(fileCount(dir.path()), 0u);
}

// The memory budget (engine/render/memory_budget.h) refuses what the device cannot hold before
// anything is allocated: bad input, exit 2, named where the resolution was given.
TEST(Limits, AFrameBeyondTheDevicesLimitsIsRefusedBeforeAllocating) {
  TempDir dir;
  const CommandResult flag =
      runFracaleido("still " + kTiny + " --time 0 --resolution 16384x16384 -o " + quoted(dir / "a.png"));
  EXPECT_EQ(flag.exitCode, 2);
  EXPECT_TRUE(
      flag.err.starts_with("fracaleido: error: --resolution: 16384x16384 needs 4 GiB per image, more than the "))
      << flag.err;
  EXPECT_TRUE(flag.err.ends_with(" allocates at once: lower the resolution\n")) << flag.err;

  const fs::path timeline = dir / "huge.yaml";
  {
    std::string text = readWholeFile(kTiny);
    const std::string from = "resolution: [64, 36]";
    text.replace(text.find(from), from.size(), "resolution: [16384, 16384]");
    std::ofstream(timeline) << text;
  }
  const CommandResult key =
      runFracaleido("render " + quoted(timeline) + " --frames 0 -o " + quoted(dir / "f_####.exr"));
  EXPECT_EQ(key.exitCode, 2);
  EXPECT_TRUE(
      key.err.starts_with(timeline.string() + ":3:22: error: output.resolution: 16384x16384 needs 4 GiB per image"))
      << key.err;
  EXPECT_EQ(fileNames(dir.path()), (std::set<std::string>{"huge.yaml"}));
}

}  // namespace fracaleido::testing
