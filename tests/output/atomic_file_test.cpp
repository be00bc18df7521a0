#include "output/atomic_file.h"

#include <gtest/gtest.h>

#include <fstream>

#include "core/errors.h"
#include "scratch_dir.h"

namespace fracaleido::output {
namespace {

namespace fs = std::filesystem;
using testing::ScratchDir;

void writeText(const fs::path& file, const std::string& text) {
  std::ofstream out(file, std::ios::trunc);
  out << text;
}

std::string readText(const fs::path& file) {
  std::ifstream in(file);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

TEST(TemporarySibling, KeepsFolderAndExtension) {
  EXPECT_EQ(temporarySibling("out/f_0012.exr", "abc123"), fs::path("out/f_0012.tmp-abc123.exr"));
  EXPECT_EQ(temporarySibling("still.png", "x"), fs::path("still.tmp-x.png"));
  EXPECT_EQ(temporarySibling("/a/b/noext", "x"), fs::path("/a/b/noext.tmp-x"));
}

TEST(AtomicFile, TempNameSitsBesideTheFinalNameAndKeepsTheExtension) {
  ScratchDir dir;
  AtomicFile file(dir / "f_0012.exr");
  EXPECT_EQ(file.finalPath(), dir / "f_0012.exr");
  EXPECT_EQ(file.tempPath().parent_path(), dir.path());
  const std::string name = file.tempPath().filename().string();  // f_0012.tmp-XXXXXX.exr
  ASSERT_EQ(name.size(), std::string("f_0012.tmp-XXXXXX.exr").size()) << name;
  EXPECT_TRUE(name.starts_with("f_0012.tmp-")) << name;
  EXPECT_TRUE(name.ends_with(".exr")) << name;
  EXPECT_EQ(name.substr(11, 6).find_first_not_of("0123456789abcdefghijklmnopqrstuvwxyz"), std::string::npos) << name;
  EXPECT_TRUE(fs::exists(file.tempPath())) << "the name is reserved at construction";
  EXPECT_FALSE(fs::exists(file.finalPath()));
}

TEST(AtomicFile, TwoWritersOfOneNameGetDifferentTempFiles) {
  ScratchDir dir;
  AtomicFile a(dir / "f.png");
  AtomicFile b(dir / "f.png");
  EXPECT_NE(a.tempPath(), b.tempPath());
}

TEST(AtomicFile, CommitRenamesOntoTheFinalName) {
  ScratchDir dir;
  {
    AtomicFile file(dir / "still.png");
    writeText(file.tempPath(), "complete");
    file.commit();
    EXPECT_TRUE(file.tempPath().empty());
  }
  EXPECT_EQ(readText(dir / "still.png"), "complete");
  EXPECT_EQ(dir.names(), std::vector<std::string>{"still.png"});
}

TEST(AtomicFile, CommitReplacesAnExistingFile) {
  ScratchDir dir;
  writeText(dir / "still.png", "old");
  AtomicFile file(dir / "still.png");
  writeText(file.tempPath(), "new");
  EXPECT_EQ(readText(dir / "still.png"), "old") << "the old file stays until the commit";
  file.commit();
  EXPECT_EQ(readText(dir / "still.png"), "new");
  EXPECT_EQ(dir.names(), std::vector<std::string>{"still.png"});
}

TEST(AtomicFile, WithoutCommitNothingIsLeft) {
  ScratchDir dir;
  fs::path temp;
  {
    AtomicFile file(dir / "f_0001.exr");
    temp = file.tempPath();
    writeText(temp, "half-written");
  }
  EXPECT_FALSE(fs::exists(temp));
  EXPECT_TRUE(dir.names().empty());
}

TEST(AtomicFile, WithoutCommitAnExistingFileIsKept) {
  ScratchDir dir;
  writeText(dir / "f.exr", "old");
  { AtomicFile file(dir / "f.exr"); }
  EXPECT_EQ(readText(dir / "f.exr"), "old");
  EXPECT_EQ(dir.names(), std::vector<std::string>{"f.exr"});
}

TEST(AtomicFile, MoveTransfersOwnership) {
  ScratchDir dir;
  AtomicFile first(dir / "a.exr");
  const fs::path temp = first.tempPath();
  {
    AtomicFile moved(std::move(first));
    EXPECT_EQ(moved.tempPath(), temp);
    EXPECT_TRUE(first.tempPath().empty());  // NOLINT(bugprone-use-after-move): documented state
  }
  EXPECT_FALSE(fs::exists(temp)) << "the new owner removed it";

  AtomicFile target(dir / "b.exr");
  const fs::path targetTemp = target.tempPath();
  AtomicFile source(dir / "c.exr");
  const fs::path sourceTemp = source.tempPath();
  target = std::move(source);
  EXPECT_FALSE(fs::exists(targetTemp)) << "assignment drops the old temp file";
  EXPECT_EQ(target.tempPath(), sourceTemp);
  target.commit();
  EXPECT_EQ(dir.names(), std::vector<std::string>{"c.exr"});
}

TEST(AtomicFile, MissingFolderIsAFailureNamingPathAndReason) {
  ScratchDir dir;
  try {
    AtomicFile file(dir / "missing" / "f.exr");
    FAIL() << "expected Failure";
  } catch (const Failure& error) {
    const std::string what = error.what();
    EXPECT_NE(what.find((dir / "missing" / "f.exr").string()), std::string::npos) << what;
    EXPECT_NE(what.find("No such file or directory"), std::string::npos) << what;
  }
  EXPECT_TRUE(dir.names().empty());
}

TEST(AtomicFile, FolderThatIsAFileIsAFailure) {
  ScratchDir dir;
  writeText(dir / "plain", "x");
  try {
    AtomicFile file(dir / "plain" / "f.exr");
    FAIL() << "expected Failure";
  } catch (const Failure& error) {
    EXPECT_NE(std::string(error.what()).find("Not a directory"), std::string::npos) << error.what();
  }
  EXPECT_EQ(dir.names(), std::vector<std::string>{"plain"});
}

TEST(AtomicFile, FailedRenameIsAFailureAndCleansUp) {
  ScratchDir dir;
  fs::create_directories(dir / "taken.exr" / "child");  // a non-empty folder cannot be replaced by a file
  {
    AtomicFile file(dir / "taken.exr");
    EXPECT_THROW(file.commit(), Failure);
  }
  EXPECT_EQ(dir.names(), std::vector<std::string>{"taken.exr"});
}

TEST(AtomicFile, SecondCommitIsAnInternalError) {
  ScratchDir dir;
  AtomicFile file(dir / "f.exr");
  file.commit();
  EXPECT_THROW(file.commit(), InternalError);
}

// checkOutputFolder: what -o is refused for before any work, and that checking leaves nothing.
std::string usageErrorOf(const fs::path& folder) {
  try {
    checkOutputFolder(folder, "-o");
  } catch (const UsageError& error) {
    return error.what();
  }
  return "";
}

TEST(CheckOutputFolder, AWritableFolderPassesAndTheProbeIsGone) {
  ScratchDir dir;
  EXPECT_EQ(usageErrorOf(dir.path()), "");
  EXPECT_TRUE(dir.names().empty());
}

TEST(CheckOutputFolder, MissingNotAFolderAndUnwritableAreUsageErrors) {
  ScratchDir dir;
  writeText(dir / "plain", "x");
  EXPECT_EQ(usageErrorOf(dir / "no"),
            "fracaleido: error: -o: the folder '" + (dir / "no").string() + "' does not exist");
  EXPECT_EQ(usageErrorOf(dir / "plain"), "fracaleido: error: -o: '" + (dir / "plain").string() + "' is not a folder");
  // /proc refuses new files even for root, whom permission bits do not stop.
  EXPECT_EQ(usageErrorOf("/proc"),
            "fracaleido: error: -o: cannot create files in the folder '/proc': No such file or directory");
  EXPECT_EQ(dir.names(), std::vector<std::string>{"plain"});
}

}  // namespace
}  // namespace fracaleido::output
