// The command line as a user meets it: exit codes 0 / 2 / 1, messages, and files written.
#include <gtest/gtest.h>

#include <map>
#include <vector>

#include "run_command.h"

namespace fracaleido::testing {
namespace {

const std::string kFixtures = std::string(FRACALEIDO_TEST_DATA) + "/cli/fixtures/";
const std::string kTiny = kFixtures + "tiny.yaml";

}  // namespace

TEST(Cli, VersionAndHelpExitZero) {
  const CommandResult version = runFracaleido("--version");
  EXPECT_EQ(version.exitCode, 0);
  EXPECT_EQ(version.out, "fracaleido 0.1.0\n");
  const CommandResult help = runFracaleido("still --help");
  EXPECT_EQ(help.exitCode, 0);
  EXPECT_NE(help.out.find("--time"), std::string::npos);
  // That one of --time and --frame is required is said, not left to the first error.
  EXPECT_TRUE(help.out.ends_with("\nGive exactly one of --time and --frame.\n")) << help.out;
}

TEST(Cli, UsageErrorsExitTwoWithOurPrefix) {
  const std::vector<std::string> commandLines = {"", "render-all", "still", "still " + kTiny + " --time 0",
                                                 "still " + kTiny + " -o x.png --bogus"};
  for (const std::string& arguments : commandLines) {
    const CommandResult result = runFracaleido(arguments);
    EXPECT_EQ(result.exitCode, 2) << arguments;
    EXPECT_TRUE(result.err.starts_with("fracaleido: error: ")) << arguments << ": " << result.err;
  }
}

TEST(Cli, StillNeedsExactlyOneOfTimeAndFrame) {
  TempDir dir;
  const std::string out = (dir / "a.png").string();
  const CommandResult neither = runFracaleido("still " + kTiny + " -o " + out);
  EXPECT_EQ(neither.exitCode, 2);
  EXPECT_EQ(neither.err, "fracaleido: error: still: give exactly one of --time or --frame\n");
  const CommandResult both = runFracaleido("still " + kTiny + " --time 0 --frame 1 -o " + out);
  EXPECT_EQ(both.exitCode, 2);
  EXPECT_EQ(fileCount(dir.path()), 0u);
}

TEST(Cli, BadFlagValuesNameTheFlag) {
  TempDir dir;
  const std::string out = " -o " + (dir / "a.png").string();
  struct Case {
    std::string arguments, message;
  };
  const Case cases[] = {
      {"--time soon", "fracaleido: error: --time: expected seconds such as 2.5s or 2.5 (not negative), got 'soon'\n"},
      {"--time -1s", "fracaleido: error: --time: expected seconds such as 2.5s or 2.5 (not negative), got '-1s'\n"},
      {"--frame 48", "fracaleido: error: --frame: frame 48 is past the last frame of the timeline (47)\n"},
      {"--time 1.99 --shutter 2", "fracaleido: error: --shutter 2: render.shutter: must be between 0 and 1, got 2\n"},
      {"--time 0 --shutter half", "fracaleido: error: --shutter half: render.shutter: expected a number, got 'half'\n"},
      {"--time 0 --resolution 64by36",
       "fracaleido: error: --resolution: expected WIDTHxHEIGHT, e.g. 1280x720, got '64by36'\n"},
      {"--time 0 --resolution 0x36",
       "fracaleido: error: --resolution: each side must be between 1 and 16384, got '0x36'\n"},
      {"--time 0 --device nosuchgpu", ""},  // message names the available devices; checked below
  };
  for (const Case& c : cases) {
    const CommandResult result = runFracaleido("still " + kTiny + " " + c.arguments + out);
    EXPECT_EQ(result.exitCode, 2) << c.arguments << ": " << result.err;
    if (!c.message.empty()) {
      EXPECT_EQ(result.err, c.message) << c.arguments;
    }
    EXPECT_EQ(fileCount(dir.path()), 0u) << c.arguments;
  }
  const CommandResult device = runFracaleido("still " + kTiny + " --time 0 --device nosuchgpu" + out);
  EXPECT_TRUE(device.err.starts_with("fracaleido: error: --device: no Vulkan device matches 'nosuchgpu'"))
      << device.err;
}

TEST(Cli, BadOutputPathsAreRefusedBeforeRendering) {
  TempDir dir;
  const CommandResult extension = runFracaleido("still " + kTiny + " --time 0 -o " + (dir / "a.bmp").string());
  EXPECT_EQ(extension.exitCode, 2);
  EXPECT_EQ(extension.err,
            "fracaleido: error: -o: unsupported output extension '.bmp' (expected .exr, .png, .tif or .jpg)\n");
  const std::string missing = (dir / "no" / "such" / "a.png").string();
  const CommandResult folder = runFracaleido("still " + kTiny + " --time 0 -o " + missing);
  EXPECT_EQ(folder.exitCode, 2);
  EXPECT_EQ(folder.err, "fracaleido: error: -o: the folder '" + (dir / "no" / "such").string() + "' does not exist\n");
  EXPECT_EQ(fileCount(dir.path()), 0u);
}

TEST(Cli, TimelineErrorsNameFileLineColumnAndKeyAndWriteNothing) {
  TempDir dir;
  const std::string typo = kFixtures + "typo.yaml";
  const std::string expected = typo + ":6:1: error: ligth: unknown key (did you mean 'light'?)\n";
  const CommandResult validate = runFracaleido("validate " + typo);
  EXPECT_EQ(validate.exitCode, 2);
  EXPECT_EQ(validate.err, expected);
  const CommandResult still = runFracaleido("still " + typo + " --time 0 -o " + (dir / "a.exr").string());
  EXPECT_EQ(still.exitCode, 2);
  EXPECT_EQ(still.err, expected);
  EXPECT_EQ(fileCount(dir.path()), 0u);
  const CommandResult missing = runFracaleido("validate " + kFixtures + "absent.yaml");
  EXPECT_EQ(missing.exitCode, 2);
  EXPECT_TRUE(missing.err.starts_with(kFixtures + "absent.yaml: error: ")) << missing.err;
}

TEST(Cli, ValidateSummarisesAGoodTimeline) {
  const CommandResult result = runFracaleido("validate " + kTiny);
  EXPECT_EQ(result.exitCode, 0) << result.err;
  EXPECT_EQ(result.out, kTiny + ": ok (48 frames, 2 s, 4 operators)\n");
}

TEST(Cli, DevicesListsLavapipe) {
  const CommandResult result = runFracaleido("devices");
  EXPECT_EQ(result.exitCode, 0) << result.err;
  EXPECT_NE(result.out.find("llvmpipe"), std::string::npos) << result.out;
  EXPECT_NE(result.out.find("(default)"), std::string::npos) << result.out;
}

TEST(Cli, SecondRunTakesShadersFromTheSpirvCache) {
  TempDir dir;
  TempDir cache;
  const std::string environment = "FRACALEIDO_CACHE_DIR=" + cache.path().string();
  const std::string arguments = "still " + kTiny + " --time 0 -o " + (dir / "a.png").string();
  ASSERT_EQ(runFracaleido(arguments, environment).exitCode, 0);
  const size_t cached = fileCount(cache.path());
  EXPECT_GE(cached, 2u);  // at least the march and shade shaders; the AO passes add theirs
  std::map<std::string, std::filesystem::file_time_type> times;
  for (const auto& entry : std::filesystem::directory_iterator(cache.path()))
    times[entry.path().string()] = entry.last_write_time();
  ASSERT_EQ(runFracaleido(arguments, environment).exitCode, 0);
  EXPECT_EQ(fileCount(cache.path()), cached);
  for (const auto& entry : std::filesystem::directory_iterator(cache.path()))
    EXPECT_EQ(entry.last_write_time(), times.at(entry.path().string())) << "cache entry rewritten: " << entry.path();
}

// A still replaces its file, and says so on stderr; --overwrite says it was meant, and the note goes.
TEST(Cli, AStillReplacingAFileSaysSo) {
  TempDir dir;
  const std::string still = "still " + kTiny + " --time 0 -o " + (dir / "a.png").string();
  const CommandResult first = runFracaleido(still);
  ASSERT_EQ(first.exitCode, 0) << first.err;
  EXPECT_EQ(first.err, "");
  const CommandResult again = runFracaleido(still);
  ASSERT_EQ(again.exitCode, 0) << again.err;
  EXPECT_EQ(again.err,
            "fracaleido: replaced the existing " + (dir / "a.png").string() + " (--overwrite says you meant to)\n");
  const CommandResult meant = runFracaleido(still + " --overwrite");
  ASSERT_EQ(meant.exitCode, 0) << meant.err;
  EXPECT_EQ(meant.err, "");
  EXPECT_EQ(fileCount(dir.path()), 1u);
}

}  // namespace fracaleido::testing
