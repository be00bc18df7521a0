// The media plug-in (engine/output/media_api.h) as a user meets it: commands that write
// nothing never load OpenImageIO or libav, writing loads them through the copy inside the
// executable, and a plug-in that cannot be loaded is a failure (exit 1) with nothing written.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <iterator>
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

// The pid glibc's loader prints at the start of a line of its log: the line that says
// "file=NAME [0];  dynamically loaded by", or (empty name) the first line, which is the
// command's own process's. -1 when there is no such line.
long pidThatLoaded(const std::string& log, const std::string& name) {
  const size_t at = name.empty() ? 0 : log.find("file=" + name + " [0];  dynamically loaded by ");
  if (at == std::string::npos || log.empty()) return -1;
  const size_t lineStart = name.empty() ? 0 : log.rfind('\n', at) + 1;  // npos + 1 == 0 on the first line
  return std::stol(log.substr(lineStart, log.find(':', lineStart) - lineStart));
}

// A PNG still opens OpenImageIO in its writer process (engine/output/image_writer_process.h),
// not in the one that loads lavapipe; an EXR still, and FRACALEIDO_IMAGE_WRITER_PROCESS=0,
// keep it in the rendering process. The bytes written are the same either way.
TEST(MediaPluginCli, APngStillIsWrittenByAProcessOfItsOwn) {
  TempDir dir;
  const std::string still = "still " + kTiny + " --time 0 --resolution 32x18 -o ";
  struct Case {
    std::string file, environment;
    bool ownProcess;
  };
  // Started through the dynamic loader (the "environment" is the start of the shell's
  // command line), /proc/self/exe is the loader, which cannot be the writer: in-process.
  for (const Case& c : {Case{"process.png", "LD_DEBUG=files", true},
                        Case{"here.png", "LD_DEBUG=files FRACALEIDO_IMAGE_WRITER_PROCESS=0", false},
                        Case{"loader.png", "LD_DEBUG=files /lib64/ld-linux-x86-64.so.2", false},
                        Case{"a.exr", "LD_DEBUG=files", false}}) {
    const CommandResult result = runFracaleido(still + (dir / c.file).string(), "FRACALEIDO_TIMINGS=1 " + c.environment);
    ASSERT_EQ(result.exitCode, 0) << result.err.substr(result.err.size() - std::min<size_t>(2000, result.err.size()));
    const long job = pidThatLoaded(result.err, "");
    const long images = pidThatLoaded(result.err, "libOpenImageIO.so.2.4");
    ASSERT_GT(job, 0) << c.file;
    ASSERT_GT(images, 0) << c.file;
    EXPECT_EQ(images != job, c.ownProcess) << c.file;
    EXPECT_EQ(result.err.find(std::string("--image-writer-process")), std::string::npos) << c.file;
    // The timings line says so too, with the writer's own memory (tools/bench/run adds it):
    // OpenImageIO's libraries alone are more than 20 MiB resident.
    const size_t timings = result.out.find("timings {");
    ASSERT_NE(timings, std::string::npos) << result.out;
    const std::string line = result.out.substr(timings, result.out.find('\n', timings) - timings);
    EXPECT_NE(line.find(c.ownProcess ? "\"writer_process\": true" : "\"writer_process\": false"), std::string::npos)
        << line;
    const size_t rss = line.find("\"writer_peak_rss_kib\": ");
    ASSERT_NE(rss, std::string::npos) << line;
    const long kib = std::stol(line.substr(rss + std::string("\"writer_peak_rss_kib\": ").size()));
    if (c.ownProcess) EXPECT_GT(kib, 20 * 1024) << line;
    else EXPECT_EQ(kib, 0) << line;
  }
  const auto bytes = [&](const std::string& name) {
    std::ifstream in(dir / name, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  };
  EXPECT_GT(bytes("process.png").size(), 100u);
  EXPECT_EQ(bytes("process.png"), bytes("here.png"));
  EXPECT_EQ(bytes("process.png"), bytes("loader.png"));
}

// The writer's argv[1] is no command of a user's: by hand it is refused with a message.
TEST(MediaPluginCli, TheWriterProcessFlagByHandIsRefused) {
  const CommandResult result = runFracaleido("--image-writer-process");
  EXPECT_EQ(result.exitCode, 2);
  EXPECT_EQ(result.err,
            "fracaleido: error: --image-writer-process: only `fracaleido still` starts this, with a socket as "
            "descriptor 3\n");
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
