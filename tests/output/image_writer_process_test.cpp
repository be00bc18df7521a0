// A still's writer process (engine/output/image_writer_process.h) and its messages
// (writer_messages.h): the same file as writeImage in-process, the same errors thrown again,
// and the caller told when the writer ends without an answer.
#include "output/image_writer_process.h"

#include <gtest/gtest.h>

#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <algorithm>
#include <regex>
#include <set>
#include <sstream>
#include <thread>
#include <tuple>
#include <vector>
#include <fstream>
#include <iterator>
#include <string>

#include "core/color_math.h"
#include "core/errors.h"
#include "output/writer_messages.h"
#include "scratch_dir.h"

namespace fracaleido::output {
namespace {

namespace fs = std::filesystem;
using testing::ScratchDir;

constexpr int kWidth = 9;
constexpr int kHeight = 4;

// Colour ramps with partial coverage, some of it above 1: all the composite and the dither touch.
FrameBuffers rampFrame() {
  FrameBuffers frame;
  frame.width = kWidth;
  frame.height = kHeight;
  for (int y = 0; y < kHeight; ++y)
    for (int x = 0; x < kWidth; ++x) {
      const float a = (x + y) % 3 == 0 ? 0.0f : (x % 2 ? 1.0f : 0.5f);
      const float r = static_cast<float>(x) / 6.0f, g = static_cast<float>(y) / 3.0f, b = 0.3f;
      frame.rgba.insert(frame.rgba.end(), {r * a, g * a, b * a, a});
    }
  return frame;
}

ImageWriteSettings srgbSettings() {
  ImageWriteSettings settings;
  settings.backgroundLinear = {0.05f, 0.2f, 0.6f};
  settings.display.encode = [](std::span<float> rgb) {
    for (float& v : rgb) v = std::clamp(linearToSrgb(v), 0.0f, 1.0f);
  };
  settings.display.colorSpace = "sRGB - Display";
  settings.display.encoding = DisplayEncoding::Srgb;
  settings.metadata = {"9.8.7", "0123456789abcdef", "timelines/devils_hedron.yaml", 12, 0.5};
  return settings;
}

std::string fileBytes(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// A message with AtomicFile's random temporary name ("a.tmp-i3979l.png") made the same every time.
std::string withoutTemporaryName(const std::string& message) {
  return std::regex_replace(message, std::regex(R"(\.tmp-[A-Za-z0-9]{6}\.)"), ".tmp-XXXXXX.");
}

// The exception `write` throws, as a reply (kind, flag, message); Written when it throws none.
template <typename Write>
WriterReply thrownBy(Write write) {
  try {
    write();
  } catch (...) {
    return replyForException(std::current_exception());
  }
  return {};
}

// The pids of this process's children that are writer processes (argv[1] is the flag), and
// of its zombie children (whose cmdline is empty: a writer nobody reaped), from /proc.
struct Children {
  std::set<long> writers;
  std::set<long> zombies;
};

Children children() {
  Children found;
  for (const fs::directory_entry& entry : fs::directory_iterator("/proc")) {
    const std::string pid = entry.path().filename().string();
    if (pid.find_first_not_of("0123456789") != std::string::npos) continue;
    std::ifstream stat(entry.path() / "stat");
    std::string line;
    std::getline(stat, line);
    const size_t afterName = line.rfind(')');
    if (afterName == std::string::npos) continue;
    std::istringstream fields(line.substr(afterName + 2));
    std::string state;
    long parent = 0;
    fields >> state >> parent;
    if (parent != static_cast<long>(getpid())) continue;
    if (state == "Z") found.zombies.insert(std::stol(pid));
    const std::string cmdline = fileBytes(entry.path() / "cmdline");
    const size_t firstEnd = cmdline.find('\0');
    if (firstEnd != std::string::npos &&
        cmdline.compare(firstEnd + 1, kImageWriterProcessFlag.size(), kImageWriterProcessFlag) == 0)
      found.writers.insert(std::stol(pid));
  }
  return found;
}

bool anyAlive(const std::set<long>& pids) {
  for (long pid : pids)
    if (fs::exists("/proc/" + std::to_string(pid))) return true;
  return false;
}

class ImageWriterProcessTest : public ::testing::Test {
 protected:
  void SetUp() override { offerImageWriterProcess(FRACALEIDO_BINARY); }
  void TearDown() override {
    offerImageWriterProcess({});
    unsetenv("FRACALEIDO_IMAGE_WRITER_PROCESS");
  }
};

// ---- Messages ---------------------------------------------------------------------------

TEST(WriterMessages, ARequestComesBackAsItWent) {
  DisplayImageRequest request;
  request.path = "shots/still ü.png";
  request.width = 1280;
  request.height = 720;
  request.colorSpace = "Rec.1886 Rec.709 - Display";
  request.encoding = DisplayEncoding::Bt1886;
  request.displayBits = 16;
  request.metadata = {"1.2.3", "fedcba9876543210", "a/b.yaml", 42, 1.75};
  const DisplayImageRequest back = decodeRequest(encodeRequest(request));
  EXPECT_EQ(back.path, request.path);
  EXPECT_EQ(back.width, 1280);
  EXPECT_EQ(back.height, 720);
  EXPECT_EQ(back.pixelValues(), 1280u * 720u * 3u);
  EXPECT_EQ(back.colorSpace, request.colorSpace);
  EXPECT_EQ(back.encoding, DisplayEncoding::Bt1886);
  EXPECT_EQ(back.displayBits, 16);
  EXPECT_EQ(back.metadata.toolVersion, "1.2.3");
  EXPECT_EQ(back.metadata.timelineHash, "fedcba9876543210");
  EXPECT_EQ(back.metadata.timelinePath, "a/b.yaml");
  EXPECT_EQ(back.metadata.frame, 42);
  EXPECT_EQ(back.metadata.timeSeconds, 1.75);
}

TEST(WriterMessages, ACutOrForeignMessageIsAnInternalError) {
  DisplayImageRequest request;
  request.path = "a.png";
  request.width = 2;
  request.height = 2;
  const std::string bytes = encodeRequest(request);
  EXPECT_THROW(decodeRequest(std::string_view(bytes).substr(0, bytes.size() - 1)), InternalError);
  EXPECT_THROW(decodeRequest(bytes + "x"), InternalError);
  EXPECT_THROW(decodeRequest(encodeReply({})), InternalError);
  EXPECT_THROW(decodeReply(bytes), InternalError);
  request.width = 0;
  EXPECT_THROW(decodeRequest(encodeRequest(request)), InternalError);
}

TEST(WriterMessages, EachKindOfErrorIsThrownAgainWithItsMessage) {
  const auto roundTrip = [](const auto& error) {
    return decodeReply(encodeReply(replyForException(std::make_exception_ptr(error))));
  };
  try {
    rethrowReply(roundTrip(InputError(FileLoc{"t.yaml", 3, 7, ""}, "output.resolution", "must be positive")));
    FAIL() << "nothing thrown";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "t.yaml:3:7: error: output.resolution: must be positive");
  }
  const WriterReply usage = roundTrip(UsageError("--bit-depth", "PNG takes 8 or 16 bits"));
  EXPECT_EQ(usage.kind, WriterReply::Kind::UsageError);
  try {
    rethrowReply(usage);
    FAIL() << "nothing thrown";
  } catch (const UsageError& e) {
    EXPECT_EQ(e.flag(), "--bit-depth");
    EXPECT_STREQ(e.what(), "fracaleido: error: --bit-depth: PNG takes 8 or 16 bits");
  }
  EXPECT_THROW(rethrowReply(roundTrip(Failure("disk full"))), Failure);
  EXPECT_EQ(roundTrip(Failure("disk full")).message, "disk full");
  EXPECT_THROW(rethrowReply(roundTrip(InternalError("a bug"))), InternalError);
  const WriterReply other = roundTrip(std::out_of_range("vector"));
  EXPECT_EQ(other.kind, WriterReply::Kind::OtherError);
  EXPECT_THROW(rethrowReply(other), std::runtime_error);
  EXPECT_NO_THROW(rethrowReply(decodeReply(encodeReply({}))));
  WriterReply written;
  written.peakRssKiB = 123456789012;
  EXPECT_EQ(decodeReply(encodeReply(written)).peakRssKiB, 123456789012);
}

// ---- The process --------------------------------------------------------------------------

TEST_F(ImageWriterProcessTest, WritesTheSameFileAsWriteImageInProcess) {
  ScratchDir dir;
  const FrameBuffers frame = rampFrame();
  for (const std::string name : {"a.png", "a.tif", "a.jpg"}) {
    const int bits = displayBitsOf(*imageFormatForPath(name), 0);  // TIFF 16, the others 8
    const std::unique_ptr<ImageWriterProcess> writer = ImageWriterProcess::start(frame.pixelCount(), bits);
    ASSERT_NE(writer, nullptr);
    EXPECT_EQ(writer->peakRssKiB(), 0);
    ASSERT_TRUE(writer->writeImage(dir / ("process-" + name), frame, srgbSettings())) << name;
    EXPECT_GT(writer->peakRssKiB(), 20 * 1024) << name;  // OpenImageIO's libraries alone
    writeImage(dir / ("here-" + name), frame, srgbSettings());
    const std::string written = fileBytes(dir / ("process-" + name));
    EXPECT_GT(written.size(), 100u) << name;
    EXPECT_EQ(written, fileBytes(dir / ("here-" + name))) << name;
  }
  EXPECT_EQ(dir.names(), (std::vector<std::string>{"here-a.jpg", "here-a.png", "here-a.tif", "process-a.jpg",
                                                   "process-a.png", "process-a.tif"}));
}

TEST_F(ImageWriterProcessTest, ThrowsTheWritersErrorsAgainOfTheSameKindAndText) {
  ScratchDir dir;
  const FrameBuffers frame = rampFrame();
  const fs::path missingFolder = dir / "gone" / "a.png";
  ImageWriteSettings twelveBits = srgbSettings();
  twelveBits.displayBits = 12;
  const auto throughProcess = [&](const fs::path& path, const ImageWriteSettings& settings) {
    return thrownBy([&] {
      const std::unique_ptr<ImageWriterProcess> writer = ImageWriterProcess::start(frame.pixelCount(), 8);
      ASSERT_NE(writer, nullptr);
      ASSERT_TRUE(writer->writeImage(path, frame, settings));
    });
  };
  const auto inProcess = [&](const fs::path& path, const ImageWriteSettings& settings) {
    return thrownBy([&] { writeImage(path, frame, settings); });
  };
  for (const auto& [path, settings, kind] :
       {std::tuple{missingFolder, srgbSettings(), WriterReply::Kind::Failure},
        std::tuple{dir / "b.png", twelveBits, WriterReply::Kind::UsageError}}) {
    const WriterReply there = throughProcess(path, settings), here = inProcess(path, settings);
    EXPECT_EQ(there.kind, kind) << there.message;
    EXPECT_EQ(there.kind, here.kind);
    EXPECT_EQ(there.flag, here.flag);
    EXPECT_EQ(withoutTemporaryName(there.message), withoutTemporaryName(here.message));
    EXPECT_FALSE(there.message.empty());
  }
  EXPECT_TRUE(dir.names().empty());
}

TEST_F(ImageWriterProcessTest, AWriterThatEndsWithoutAnAnswerIsReportedNotThrown) {
  offerImageWriterProcess("/bin/true");  // exits at once, reading nothing
  ScratchDir dir;
  const FrameBuffers frame = rampFrame();
  const std::unique_ptr<ImageWriterProcess> writer = ImageWriterProcess::start(frame.pixelCount(), 8);
  ASSERT_NE(writer, nullptr);
  EXPECT_FALSE(writer->writeImage(dir / "a.png", frame, srgbSettings()));
  EXPECT_EQ(writer->endedWithoutAnswer(), "exit status 0");
  EXPECT_TRUE(dir.names().empty());
}

TEST_F(ImageWriterProcessTest, NothingStartsWithoutAnOfferOrWhenTheEnvironmentSaysZero) {
  setenv("FRACALEIDO_IMAGE_WRITER_PROCESS", "0", 1);
  EXPECT_EQ(ImageWriterProcess::start(4, 8), nullptr);
  unsetenv("FRACALEIDO_IMAGE_WRITER_PROCESS");
  EXPECT_NE(ImageWriterProcess::start(4, 8), nullptr);
  offerImageWriterProcess({});
  EXPECT_EQ(ImageWriterProcess::start(4, 8), nullptr);
}

TEST_F(ImageWriterProcessTest, AWriterAskedNothingExitsWhenItsJobDoesAndIsReaped) {
  // Started and dropped (a job that failed before its write): the destructor's close is the
  // writer's end of input; it exits once it has loaded the plug-in, and is reaped (no zombie).
  const std::set<long> before = children().writers;  // other tests' writers, in a shared process
  std::set<long> mine;
  {
    std::vector<std::unique_ptr<ImageWriterProcess>> writers;
    for (int i = 0; i < 3; ++i) writers.push_back(ImageWriterProcess::start(16, 8));
    for (long pid : children().writers)
      if (!before.contains(pid)) mine.insert(pid);
    EXPECT_EQ(mine.size(), 3u);
  }
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(30);
  while (anyAlive(mine) && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  EXPECT_FALSE(anyAlive(mine)) << "a writer is still there, or a zombie";
}

TEST_F(ImageWriterProcessTest, AWriterThatDiesMidWriteLeavesNoTemporaryFileAndSaysHowItEnded) {
  // A stand-in writer that dies as a crashed one would: its AtomicFile's temporary file left
  // behind, no answer. Another job's older temporary file of the same name must stay.
  ScratchDir dir;
  const fs::path output = dir / "a.png";
  const fs::path olderTemporary = dir / "a.tmp-olderx.png";
  std::ofstream(olderTemporary) << "another job's";
  fs::last_write_time(olderTemporary, fs::file_time_type::clock::now() - std::chrono::hours(1));
  const fs::path script = dir / "dying-writer";
  std::ofstream(script) << "#!/bin/sh\ntouch '" << (dir / "a.tmp-k3x9q2.png").string() << "'\nexit 3\n";
  fs::permissions(script, fs::perms::owner_all);
  offerImageWriterProcess(script);
  const FrameBuffers frame = rampFrame();
  const std::unique_ptr<ImageWriterProcess> writer = ImageWriterProcess::start(frame.pixelCount(), 8);
  ASSERT_NE(writer, nullptr);
  EXPECT_FALSE(writer->writeImage(output, frame, srgbSettings()));
  EXPECT_EQ(writer->endedWithoutAnswer(), "exit status 3");
  EXPECT_EQ(dir.names(), (std::vector<std::string>{"a.tmp-olderx.png", "dying-writer"}));
}

TEST_F(ImageWriterProcessTest, AWriterWritesOneImage) {
  ScratchDir dir;
  const FrameBuffers frame = rampFrame();
  const std::unique_ptr<ImageWriterProcess> writer = ImageWriterProcess::start(frame.pixelCount(), 8);
  ASSERT_NE(writer, nullptr);
  ASSERT_TRUE(writer->writeImage(dir / "a.png", frame, srgbSettings()));
  EXPECT_THROW(writer->writeImage(dir / "b.png", frame, srgbSettings()), InternalError);
  FrameBuffers wrong = frame;
  wrong.rgba.pop_back();
  EXPECT_THROW(ImageWriterProcess::start(frame.pixelCount(), 8)->writeImage(dir / "c.png", wrong, srgbSettings()),
               InternalError);
  EXPECT_EQ(dir.names(), std::vector<std::string>{"a.png"});
}

}  // namespace
}  // namespace fracaleido::output
