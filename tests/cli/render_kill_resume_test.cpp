// What a farm relies on when nodes die: renders are bit-identical (the same frame twice, or a
// --resume'd run against an uninterrupted one), and `render` killed with SIGKILL at any point
// (starting up, rendering, in the middle of writing a file) never leaves a partial file under a
// final name; --resume then removes the leftovers and completes the set byte for byte.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <poll.h>
#include <signal.h>
#include <sys/inotify.h>
#include <sys/wait.h>
#include <unistd.h>

#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <map>

#include "run_command.h"

namespace fracaleido::testing {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

const std::string kShot = std::string(FRACALEIDO_TEST_DATA) + "/farm/fixtures/farm-24.yaml";
constexpr int kFrames = 12;  // frames 0-11 of the 24-frame shot, at its 64x36

std::string bytesOf(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// Final-named frames (f_0003.exr) and temporaries (f_0003.tmp-k3x9q2.exr) in a folder.
struct FolderContents {
  std::map<std::string, std::string> frames;  // name -> bytes
  std::vector<std::string> temporaries;
};

FolderContents contentsOf(const fs::path& dir) {
  FolderContents contents;
  for (const auto& entry : fs::directory_iterator(dir)) {
    const std::string name = entry.path().filename().string();
    if (name.find(".tmp-") != std::string::npos)
      contents.temporaries.push_back(name);
    else
      contents.frames[name] = bytesOf(entry.path());
  }
  return contents;
}

std::string renderCommand(const std::string& pattern, const std::string& flags) {
  return "render " + kShot + " -o '" + pattern + "' --frames 0-" + std::to_string(kFrames - 1) + " " + flags;
}

// Every final-named file must be one the reference render wrote, byte for byte, and must read
// back as a 64x36 image: a partial file under a final name fails here.
void expectOnlyCompleteFrames(const fs::path& dir, const FolderContents& reference, const std::string& round) {
  for (const auto& [name, bytes] : contentsOf(dir).frames) {
    ASSERT_TRUE(reference.frames.count(name)) << round << ": unexpected file " << name;
    auto in = OIIO::ImageInput::open((dir / name).string());
    ASSERT_TRUE(in) << round << ": " << name << " does not read back: " << OIIO::geterror();
    EXPECT_EQ(in->spec().width, 64) << round << ": " << name;
    EXPECT_EQ(in->spec().height, 36) << round << ": " << name;
    EXPECT_TRUE(bytes == reference.frames.at(name)) << round << ": " << name << " differs from the reference render";
  }
}

// `fracaleido ARGS...` as a child process with its output discarded; returns its pid.
pid_t spawnRender(const std::string& pattern) {
  const std::vector<std::string> args = {
      FRACALEIDO_BINARY, "render", kShot, "-o", pattern, "--frames", "0-" + std::to_string(kFrames - 1), "--resume"};
  const pid_t pid = ::fork();
  if (pid == 0) {
    const int null = ::open("/dev/null", O_RDWR);
    ::dup2(null, 0);
    ::dup2(null, 1);
    ::dup2(null, 2);
    std::vector<char*> argv;
    for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    ::execv(argv[0], argv.data());
    ::_exit(127);
  }
  return pid;
}

// SIGKILLs `pid` and reaps it; true when it was still running (the kill landed mid-run).
bool killAndReap(pid_t pid) {
  int status = 0;
  const bool running = ::waitpid(pid, &status, WNOHANG) == 0;
  if (running) {
    ::kill(pid, SIGKILL);
    ::waitpid(pid, &status, 0);
  }
  return running;
}

// Starts a render into `dir` and kills it at once when `killNow(file)` holds for a file the
// render creates there or renames into place (inotify: no clock, so a loaded machine kills at
// the same point of the run as an idle one); returns whether it was killed before it ended.
template <class Predicate>
bool killAt(const fs::path& dir, const std::string& pattern, Predicate killNow) {
  const int watch = ::inotify_init1(IN_CLOEXEC);
  EXPECT_GE(watch, 0);
  ::inotify_add_watch(watch, dir.c_str(), IN_CREATE | IN_MOVED_TO);
  const pid_t pid = spawnRender(pattern);
  alignas(inotify_event) char buffer[4096];
  bool seen = false, exited = false;
  // Only a guard against a render that hangs; the kill itself waits for no time.
  const Clock::time_point give_up = Clock::now() + std::chrono::seconds(60);
  while (!seen && Clock::now() < give_up) {
    pollfd fd{watch, POLLIN, 0};
    if (::poll(&fd, 1, 100) <= 0) {
      int status = 0;
      if ((exited = ::waitpid(pid, &status, WNOHANG) == pid)) break;  // done before the event
      continue;
    }
    const ssize_t n = ::read(watch, buffer, sizeof buffer);
    for (ssize_t at = 0; at < n;) {
      const auto* event = reinterpret_cast<const inotify_event*>(buffer + at);
      if (event->len > 0 && killNow(std::string(event->name))) seen = true;
      at += static_cast<ssize_t>(sizeof(inotify_event) + event->len);
    }
  }
  if (!exited) killAndReap(pid);
  ::close(watch);
  return seen;
}

bool isTemporary(const std::string& name) { return name.find(".tmp-") != std::string::npos; }

// Kills the render the moment it creates a temporary file (it is then encoding or writing a
// frame); returns whether that left the temporary file behind, i.e. the kill landed before the
// rename.
bool killWhileWriting(const fs::path& dir, const std::string& pattern) {
  return killAt(dir, pattern, isTemporary) && !contentsOf(dir).temporaries.empty();
}

// Kills the render once `frames` more frames than `dir` holds now are in place (it is then
// rendering the next one).
void killAfterFrames(const fs::path& dir, const std::string& pattern, int frames) {
  int renamed = 0;
  killAt(dir, pattern, [&](const std::string& name) { return !isTemporary(name) && ++renamed >= frames; });
}

std::string dateTimeOf(const fs::path& path) {
  auto in = OIIO::ImageInput::open(path.string());
  const OIIO::ParamValue* value = in ? in->spec().find_attribute("DateTime") : nullptr;
  return value ? value->get_string() : std::string("(none)");
}

}  // namespace

// No clock reaches a file (OIIO stamps EXR and TIFF with the time unless told otherwise).
TEST(RenderDeterminism, SameFrameTwiceIsByteIdenticalInEveryFormat) {
  for (const std::string extension : {"exr", "png", "tif"}) {
    TempDir first, second;
    for (const TempDir* dir : {&first, &second}) {
      const CommandResult result =
          runFracaleido("render " + kShot + " -o '" + (*dir / ("f_####." + extension)).string() + "' --frames 7");
      ASSERT_EQ(result.exitCode, 0) << result.err;
    }
    const std::string a = bytesOf(first / ("f_0007." + extension)), b = bytesOf(second / ("f_0007." + extension));
    EXPECT_GT(a.size(), 100u) << extension;
    EXPECT_TRUE(a == b) << extension << ": two renders of frame 7 differ";
    EXPECT_EQ(dateTimeOf(first / ("f_0007." + extension)), "(none)") << extension;
  }
}

// SOURCE_DATE_EPOCH (reproducible-builds.org) names the one date a file may carry.
TEST(RenderDeterminism, DateTimeOnlyFromSourceDateEpoch) {
  for (const std::string extension : {"exr", "tif"}) {
    TempDir dated;
    ASSERT_EQ(runFracaleido("render " + kShot + " -o '" + (dated / ("f_####." + extension)).string() + "' --frames 2",
                            "SOURCE_DATE_EPOCH=1000000000")
                  .exitCode,
              0);
    EXPECT_EQ(dateTimeOf(dated / ("f_0002." + extension)), "2001:09:09 01:46:40") << extension;
  }
  TempDir dir;
  const CommandResult bad = runFracaleido("render " + kShot + " -o '" + (dir / "f_####.exr").string() + "' --frames 2",
                                          "SOURCE_DATE_EPOCH=soon");
  EXPECT_EQ(bad.exitCode, 2);
  EXPECT_EQ(bad.err, "fracaleido: error: SOURCE_DATE_EPOCH: expected whole seconds since 1970-01-01 UTC, got 'soon'\n");
  EXPECT_EQ(fileCount(dir.path()), 0u);
}

// SIGKILL while starting up, while rendering (after a frame is in place), in the middle of
// writing a file and later in the run (three frames on); after each, the folder holds only
// complete frames; --resume finishes the set.
TEST(RenderKillResume, KilledAnywhereThenResumedMatchesAnUninterruptedRender) {
  int caughtWriting = 0;
  for (const std::string extension : {"exr", "png"}) {
    TempDir referenceDir, dir;
    const std::string name = "f_####." + extension;
    const CommandResult reference = runFracaleido(renderCommand((referenceDir / name).string(), ""));
    ASSERT_EQ(reference.exitCode, 0) << reference.err;
    const FolderContents expected = contentsOf(referenceDir.path());
    ASSERT_EQ(expected.frames.size(), static_cast<size_t>(kFrames));

    // Each round resumes what the previous kills left.
    const std::string pattern = (dir / name).string();
    killAndReap(spawnRender(pattern));
    expectOnlyCompleteFrames(dir.path(), expected, extension + " starting up");
    killAfterFrames(dir.path(), pattern, 1);
    expectOnlyCompleteFrames(dir.path(), expected, extension + " after a frame");
    // The write of a 64x36 frame is short: a few tries, so the test does not hang on luck.
    for (int attempt = 0; attempt < 3 && !killWhileWriting(dir.path(), pattern); ++attempt) {
    }
    caughtWriting += contentsOf(dir.path()).temporaries.empty() ? 0 : 1;
    expectOnlyCompleteFrames(dir.path(), expected, extension + " writing");
    killAfterFrames(dir.path(), pattern, 3);
    expectOnlyCompleteFrames(dir.path(), expected, extension + " three frames on");
    const size_t leftovers = contentsOf(dir.path()).temporaries.size();
    const CommandResult resumed = runFracaleido(renderCommand(pattern, "--resume"));
    ASSERT_EQ(resumed.exitCode, 0) << resumed.err;
    if (leftovers > 0) {
      EXPECT_NE(resumed.out.find("removed " + std::to_string(leftovers) + " leftover temporary file"),
                std::string::npos)
          << resumed.out;
    }
    const FolderContents after = contentsOf(dir.path());
    EXPECT_TRUE(after.temporaries.empty()) << after.temporaries.front();
    ASSERT_EQ(after.frames.size(), static_cast<size_t>(kFrames));
    for (const auto& [frame, bytes] : expected.frames)
      EXPECT_TRUE(after.frames.at(frame) == bytes) << extension << ": " << frame << " differs after kills and --resume";
  }
  EXPECT_GE(caughtWriting, 1) << "no kill landed while a frame was being written";
}

}  // namespace fracaleido::testing
