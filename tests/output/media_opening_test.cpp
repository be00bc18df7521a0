// output/media_opening.h: the embedded plug-in loads from a memory file and, where those are
// refused, from a temporary file that is gone once loaded.
#include "output/media_opening.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "core/errors.h"
#include "core/version.h"
#include "output/media_blob.h"

namespace fracaleido::output {
namespace {

namespace fs = std::filesystem;

// TMPDIR pointed at a fresh folder for the test's life.
class TemporaryFolder {
 public:
  TemporaryFolder() : path_(fs::temp_directory_path() / ("fracaleido-opening-" + std::to_string(::getpid()))) {
    fs::create_directories(path_);
    ::setenv("TMPDIR", path_.c_str(), 1);
  }
  ~TemporaryFolder() {
    ::unsetenv("TMPDIR");
    fs::remove_all(path_);
  }
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

TEST(MediaOpening, FromAMemoryFile) {
  const MediaApi* api = openPluginBytes(embeddedMediaPlugin(), PluginCarrier::MemoryFile);
  ASSERT_NE(api, nullptr);
  EXPECT_STREQ(api->buildVersion, kVersion);
  EXPECT_NE(api->readImageInfo, nullptr);
}

TEST(MediaOpening, FromATemporaryFileThatIsRemovedOnceLoaded) {
  const TemporaryFolder folder;
  const MediaApi* api = openPluginBytes(embeddedMediaPlugin(), PluginCarrier::TemporaryFile);
  ASSERT_NE(api, nullptr);
  EXPECT_STREQ(api->buildVersion, kVersion);
  EXPECT_TRUE(fs::is_empty(folder.path()));
}

TEST(MediaOpening, BytesThatAreNoLibraryAreAFailureAndLeaveNoFile) {
  const TemporaryFolder folder;
  const std::vector<unsigned char> notElf(64, 'x');
  try {
    openPluginBytes(notElf, PluginCarrier::TemporaryFile);
    FAIL() << "no Failure";
  } catch (const Failure& e) {
    const std::string message = e.what();
    EXPECT_TRUE(message.starts_with("cannot load the media plug-in '" + (folder.path() / "fracaleido-media-").string()))
        << message;
    EXPECT_NE(message.find("invalid ELF header"), std::string::npos) << message;
  }
  EXPECT_TRUE(fs::is_empty(folder.path()));
}

}  // namespace
}  // namespace fracaleido::output
