// output/media_opening.h: the embedded plug-in loads from a memory file and, where those are
// refused, from a temporary file that is gone once loaded; its libraries open ahead of it in
// the embedded order, each after the ones it needs.
#include "output/media_opening.h"

#include <dlfcn.h>
#include <gtest/gtest.h>
#include <link.h>
#include <unistd.h>

#include <algorithm>
#include <map>
#include <sstream>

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

std::vector<std::string> lines(std::string_view text) {
  std::vector<std::string> out;
  std::istringstream in{std::string(text)};
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

// The DT_NEEDED sonames of a library this process has loaded, from its dynamic section.
std::vector<std::string> neededBy(const std::string& soname) {
  void* handle = dlopen(soname.c_str(), RTLD_NOW | RTLD_NOLOAD);
  if (!handle) return {};
  link_map* map = nullptr;
  dlinfo(handle, RTLD_DI_LINKMAP, &map);
  const char* strings = nullptr;
  for (const ElfW(Dyn)* d = map->l_ld; d->d_tag != DT_NULL; ++d)
    if (d->d_tag == DT_STRTAB) strings = reinterpret_cast<const char*>(d->d_un.d_ptr);  // relocated by ld.so
  std::vector<std::string> needed;
  for (const ElfW(Dyn)* d = map->l_ld; d->d_tag != DT_NULL; ++d)
    if (d->d_tag == DT_NEEDED && strings) needed.emplace_back(strings + d->d_un.d_val);
  dlclose(handle);
  return needed;
}

TEST(MediaOpening, LibrariesOpenInTheOrderGivenAndThoseThatDoNotAreSkipped) {
  dlerror();
  EXPECT_EQ(openLibrariesInOrder("libz.so.1\nlibfracaleido-nowhere.so.7\n\nlibm.so.6"), 2);
  EXPECT_EQ(dlerror(), nullptr) << "a skipped library's message must not outlive the call";
  void* z = dlopen("libz.so.1", RTLD_NOW | RTLD_NOLOAD);
  EXPECT_NE(z, nullptr);
  if (z) dlclose(z);
  EXPECT_EQ(openLibrariesInOrder(""), 0);
}

TEST(MediaOpening, TheEmbeddedOrderPutsEachLibraryAfterTheOnesItNeeds) {
  const std::vector<std::string> order = lines(embeddedMediaLoadOrder());
  ASSERT_GT(order.size(), 10u);
  std::map<std::string, size_t> position;
  for (size_t i = 0; i < order.size(); ++i) {
    EXPECT_EQ(order[i].find('/'), std::string::npos) << "a soname, not a path: " << order[i];
    EXPECT_TRUE(position.emplace(order[i], i).second) << order[i] << " twice";
  }
  ASSERT_TRUE(position.count("libOpenImageIO.so.2.4"));
  ASSERT_TRUE(position.count("libavcodec.so.59"));
  // A few do not bind on their own (Debian's libtheoraenc leans on libtheoradec without naming
  // it): the plug-in's load takes those. The rest open here.
  EXPECT_GE(openLibrariesInOrder(embeddedMediaLoadOrder()), static_cast<int>(order.size() * 9 / 10));
  size_t checked = 0;
  for (const std::string& library : order)
    for (const std::string& needed : neededBy(library)) {
      const auto found = position.find(needed);
      if (found == position.end()) continue;  // loaded before the list starts (libc, the loader)
      EXPECT_LT(found->second, position[library]) << library << " needs " << needed << ", listed after it";
      ++checked;
    }
  EXPECT_GT(checked, order.size()) << "the dynamic sections were not read";
}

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
