// output/media_library.h: the media plug-in comes from inside the executable, and opening it
// is what brings OpenImageIO and libav into the process. This executable links neither.
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <string>

#include "core/errors.h"
#include "core/version.h"
#include "output/media_blob.h"
#include "output/media_library.h"

namespace fracaleido::output {
namespace {

bool mapped(const std::string& library) {
  std::ifstream maps("/proc/self/maps");
  std::string line;
  while (std::getline(maps, line))
    if (line.find(library) != std::string::npos) return true;
  return false;
}

TEST(MediaLibrary, TheEmbeddedPluginIsAnElfSharedObject) {
  const std::span<const unsigned char> bytes = embeddedMediaPlugin();
  ASSERT_GT(bytes.size(), size_t{64});
  EXPECT_EQ(std::string(bytes.begin() + 1, bytes.begin() + 4), "ELF");
  EXPECT_EQ(bytes[16], 3);  // e_type ET_DYN
}

// One test, as the process opens the plug-in once: before, neither library is in it.
TEST(MediaLibrary, OpeningThePluginBringsOpenImageIoAndLibav) {
  ::unsetenv("FRACALEIDO_MEDIA_PLUGIN");
  EXPECT_FALSE(mapped("libOpenImageIO.so"));
  EXPECT_FALSE(mapped("libavcodec.so"));
  startLoadingMedia();
  startLoadingMedia();  // a second start does nothing
  const MediaApi& api = mediaApi();
  EXPECT_EQ(api.apiVersion, kMediaApiVersion);
  EXPECT_STREQ(api.buildVersion, kVersion);
  EXPECT_NE(api.writeImage, nullptr);
  EXPECT_NE(api.openVideoEncoder, nullptr);
  EXPECT_EQ(&mediaApi(), &api);
  EXPECT_TRUE(mapped("libOpenImageIO.so"));
  EXPECT_TRUE(mapped("libavcodec.so"));
  EXPECT_TRUE(mapped("/memfd:fracaleido-media.so"));  // the embedded copy (media_blob.h)
}

}  // namespace
}  // namespace fracaleido::output
