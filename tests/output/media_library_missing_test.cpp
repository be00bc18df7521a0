// output/media_library.h when the plug-in that $FRACALEIDO_MEDIA_PLUGIN names cannot be
// loaded: every call that needs it is a Failure naming the file and the loader's reason, and
// nothing is written. A process of its own, as a process
// opens the plug-in (or fails to) once.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>

#include "core/errors.h"
#include "output/image_writer.h"
#include "output/media_library.h"

namespace fracaleido::output {
namespace {

namespace fs = std::filesystem;

TEST(MediaLibraryMissing, EveryWriteIsAFailureNamingTheFile) {
  const fs::path folder = fs::temp_directory_path() / ("fracaleido-media-missing-" + std::to_string(::getpid()));
  fs::create_directories(folder);
  const fs::path absent = folder / "fracaleido-media.so";
  ::setenv("FRACALEIDO_MEDIA_PLUGIN", absent.c_str(), 1);
  const std::string expected = "cannot load the media plug-in '" + absent.string() + "': " + absent.string() +
                               ": cannot open shared object file: No such file or directory";
  FrameBuffers frame;
  frame.width = frame.height = 1;
  frame.rgba = {0, 0, 0, 1};
  for (int attempt = 0; attempt < 2; ++attempt) {  // the answer is kept, not retried
    try {
      writeImage(folder / "a.exr", frame, {});
      ADD_FAILURE() << "writeImage did not throw";
    } catch (const Failure& e) {
      EXPECT_EQ(std::string(e.what()), expected);
    }
  }
  EXPECT_TRUE(fs::is_empty(folder));
  fs::remove_all(folder);
  ::unsetenv("FRACALEIDO_MEDIA_PLUGIN");
}

TEST(MediaLibraryMissing, AFileThatIsNoLibraryIsAFailureWithTheLoadersReason) {
  // In a freshly started child ("threadsafe" re-runs this test alone): a process settles the
  // plug-in's answer once, and the test above may have settled it already.
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  const fs::path fake = fs::temp_directory_path() / ("fracaleido-not-a-plugin-" + std::to_string(::getpid()) + ".so");
  { std::ofstream(fake) << "not an ELF file"; }
  EXPECT_EXIT(
      {
        ::setenv("FRACALEIDO_MEDIA_PLUGIN", fake.c_str(), 1);
        try {
          mediaApi();
        } catch (const Failure& e) {
          const std::string message = e.what();
          const std::string prefix = "cannot load the media plug-in '" + fake.string() + "': ";
          std::_Exit(message.starts_with(prefix) && message.find("file too short") != std::string::npos ? 7 : 8);
        }
        std::_Exit(9);
      },
      ::testing::ExitedWithCode(7), "");
  fs::remove(fake);
}

}  // namespace
}  // namespace fracaleido::output
