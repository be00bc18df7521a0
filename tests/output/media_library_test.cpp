// output/media_library.h: where the media plug-in is looked for, and that opening it is what
// brings OpenImageIO and libav into the process. This executable links neither library.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "core/errors.h"
#include "core/version.h"
#include "output/media_library.h"

namespace fracaleido::output {
namespace {

namespace fs = std::filesystem;

bool mapped(const std::string& library) {
  std::ifstream maps("/proc/self/maps");
  std::string line;
  while (std::getline(maps, line))
    if (line.find(library) != std::string::npos) return true;
  return false;
}

TEST(MediaLibrary, CandidatesStartBesideTheExecutableThenTheBuildTree) {
  ::unsetenv("FRACALEIDO_MEDIA_PLUGIN");
  const std::vector<fs::path> candidates = mediaPluginCandidates();
  ASSERT_EQ(candidates.size(), 2u);
  const fs::path executable = fs::read_symlink("/proc/self/exe");
  EXPECT_EQ(candidates[0], executable.parent_path() / ".." / "lib" / "fracaleido" / "fracaleido-media.so");
  EXPECT_EQ(candidates[1].filename(), "fracaleido-media.so");
  EXPECT_TRUE(fs::exists(candidates[1])) << candidates[1];
}

TEST(MediaLibrary, TheEnvironmentNamesTheOnlyCandidate) {
  ::setenv("FRACALEIDO_MEDIA_PLUGIN", "/opt/studio/fracaleido-media.so", 1);
  const std::vector<fs::path> candidates = mediaPluginCandidates();
  ::unsetenv("FRACALEIDO_MEDIA_PLUGIN");
  ASSERT_EQ(candidates.size(), 1u);
  EXPECT_EQ(candidates[0], "/opt/studio/fracaleido-media.so");
  ::setenv("FRACALEIDO_MEDIA_PLUGIN", "", 1);  // empty counts as unset
  EXPECT_EQ(mediaPluginCandidates().size(), 2u);
  ::unsetenv("FRACALEIDO_MEDIA_PLUGIN");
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
  EXPECT_TRUE(mapped("fracaleido-media.so"));
}

}  // namespace
}  // namespace fracaleido::output
