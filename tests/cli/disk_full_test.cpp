// A full disk while writing: the frame fails with exit 1, and nothing half-written is left
// under a final name (nor a temporary file). Simulated with a tiny tmpfs, which needs root
// (CI runs as root); elsewhere the test is skipped.
#include <gtest/gtest.h>
#include <sys/mount.h>

#include "run_command.h"

namespace fracaleido::testing {
namespace {

const std::string kTiny = std::string(FRACALEIDO_TEST_DATA) + "/cli/fixtures/tiny.yaml";

class TinyDisk : public ::testing::Test {
 protected:
  void SetUp() override {
    // 8 KiB: room for a few tiny frames, not for a 640x360 one.
    if (::mount("tmpfs", dir_.path().c_str(), "tmpfs", 0, "size=8k") != 0)
      GTEST_SKIP() << "cannot mount a tmpfs here (not root?)";
    mounted_ = true;
  }
  void TearDown() override {
    if (mounted_) ::umount(dir_.path().c_str());
  }
  TempDir dir_;
  bool mounted_ = false;
};

}  // namespace

TEST_F(TinyDisk, StillOntoAFullDiskFailsWithExitOneAndLeavesNothing) {
  for (const char* name : {"frame.exr", "frame.png", "frame.tif", "frame.jpg"}) {
    const CommandResult result =
        runFracaleido("still " + kTiny + " --time 0 --resolution 640x360 -o " + (dir_ / name).string());
    EXPECT_EQ(result.exitCode, 1) << name << ": " << result.err;
    EXPECT_TRUE(result.err.starts_with("fracaleido: error: ")) << result.err;
    EXPECT_EQ(fileCount(dir_.path()), 0u) << name << ": a partial or temporary file was left";
  }
}

TEST_F(TinyDisk, RenderOntoAFullDiskKeepsTheFramesThatFitAndNoPartialOne) {
  const CommandResult result =
      runFracaleido("render " + kTiny + " --resolution 96x54 -o '" + (dir_ / "f_####.png").string() + "'");
  EXPECT_EQ(result.exitCode, 1) << result.err;
  EXPECT_NE(result.err.find("No space left on device"), std::string::npos) << result.err;
  EXPECT_GE(fileCount(dir_.path()), 1u) << "the frames that fitted are kept";
  // Whatever was written is complete: every file has its final name and reads back.
  for (const auto& entry : std::filesystem::directory_iterator(dir_.path())) {
    const std::string name = entry.path().filename().string();
    EXPECT_EQ(name.find(".tmp-"), std::string::npos) << name;
    EXPECT_GT(entry.file_size(), 0u) << name;
  }
}

}  // namespace fracaleido::testing
