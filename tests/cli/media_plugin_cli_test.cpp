// The media plug-in (engine/output/media_api.h) as a user meets it: commands that write
// nothing never load OpenImageIO or libav, writing loads them through the copy inside the
// executable, and a plug-in that cannot be loaded is a failure (exit 1) with nothing written.
#include <gtest/gtest.h>

#include <string>

#include "run_command.h"

namespace fracaleido::testing {
namespace {

const std::string kFixtures = std::string(FRACALEIDO_TEST_DATA) + "/cli/fixtures/";
const std::string kTiny = kFixtures + "tiny.yaml";

size_t fileCount(const std::filesystem::path& dir) {
  size_t count = 0;
  for ([[maybe_unused]] const auto& entry : std::filesystem::directory_iterator(dir)) ++count;
  return count;
}

// glibc's loader lists every object it opens under LD_DEBUG=files (on stderr).
TEST(MediaPluginCli, ValidateAndVersionLoadNeitherOpenImageIoNorLibav) {
  for (const std::string& arguments : {std::string("--version"), "validate " + kTiny}) {
    const CommandResult result = runFracaleido(arguments, "LD_DEBUG=files");
    ASSERT_EQ(result.exitCode, 0) << arguments << ": " << result.err;
    ASSERT_NE(result.err.find("libc.so.6"), std::string::npos) << "LD_DEBUG listed nothing: " << result.err;
    EXPECT_EQ(result.err.find("libOpenImageIO"), std::string::npos) << arguments;
    EXPECT_EQ(result.err.find("libavcodec"), std::string::npos) << arguments;
    EXPECT_EQ(result.err.find("/proc/self/fd/"), std::string::npos) << arguments;
  }
}

TEST(MediaPluginCli, AStillOpensThePluginsLibrariesLeavesFirstThenTheEmbeddedPlugin) {
  TempDir dir;
  const CommandResult result =
      runFracaleido("still " + kTiny + " --time 0 --resolution 32x18 -o " + (dir / "a.png").string(), "LD_DEBUG=files");
  ASSERT_EQ(result.exitCode, 0) << result.err;
  // The loader says who opened each library: OpenImageIO's own library first, then
  // OpenImageIO, both by the executable (in tools/cmake/MediaLoadOrder.cmake's order), then
  // the plug-in from memory, whose OpenImageIO is there already.
  const auto opened = [&](const std::string& file) {
    return result.err.find("file=" + file + " [0];  dynamically loaded by ");
  };
  const size_t util = opened("libOpenImageIO_Util.so.2.4"), oiio = opened("libOpenImageIO.so.2.4");
  const size_t plugin = result.err.find("file=/proc/self/fd/");
  ASSERT_NE(oiio, std::string::npos) << result.err.substr(0, 2000);
  ASSERT_NE(util, std::string::npos);
  ASSERT_NE(plugin, std::string::npos) << "the embedded copy was not loaded";
  EXPECT_LT(util, oiio);
  EXPECT_LT(oiio, plugin);
  EXPECT_TRUE(std::filesystem::exists(dir / "a.png"));
}

TEST(MediaPluginCli, TheEnvironmentLoadsThePluginFileItNames) {
  TempDir dir;
  const std::string plugin = FRACALEIDO_MEDIA_FILE;
  const CommandResult result = runFracaleido("still " + kTiny + " --time 0 --resolution 32x18 -o " + (dir / "a.png").string(),
                                             "LD_DEBUG=files FRACALEIDO_MEDIA_PLUGIN=" + plugin);
  ASSERT_EQ(result.exitCode, 0) << result.err;
  const size_t oiio = result.err.find("file=libOpenImageIO.so");
  ASSERT_NE(oiio, std::string::npos);
  const std::string line = result.err.substr(oiio, result.err.find('\n', oiio) - oiio);
  EXPECT_NE(line.find("needed by " + plugin), std::string::npos) << line;
  EXPECT_EQ(result.err.find("/proc/self/fd/"), std::string::npos) << "the embedded copy was loaded too";
  EXPECT_TRUE(std::filesystem::exists(dir / "a.png"));
}

TEST(MediaPluginCli, AMissingPluginIsAFailureAndWritesNothing) {
  TempDir dir;
  const std::string absent = (dir / "lib" / "fracaleido-media.so").string();
  const std::string expected = "fracaleido: error: cannot load the media plug-in '" + absent + "': " + absent +
                               ": cannot open shared object file: No such file or directory\n";
  for (const std::string name : {"a.png", "a.exr", "a.mp4"}) {
    const std::string command = name == "a.mp4" ? "render " : "still ";
    const std::string when = name == "a.mp4" ? " --frames 0-1" : " --time 0";
    const CommandResult result = runFracaleido(command + kTiny + when + " --resolution 32x18 -o " + (dir / name).string(),
                                               "FRACALEIDO_MEDIA_PLUGIN=" + absent);
    EXPECT_EQ(result.exitCode, 1) << name << ": " << result.err;
    EXPECT_EQ(result.err, expected) << name;
    EXPECT_EQ(fileCount(dir.path()), 0u) << name;
  }
}

}  // namespace
}  // namespace fracaleido::testing
