#include "output/image_writer_process.h"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <charconv>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <mutex>
#include <optional>
#include <string>
#include <system_error>
#include <thread>
#include <vector>

#include "core/errors.h"
#include "output/atomic_file.h"
#include "output/media_library.h"
#include "output/writer_messages.h"

namespace fracaleido::output {
namespace {

namespace fs = std::filesystem;

// Where the writer process finds its end of the socket. Both ends are kept above the standard
// streams: an end that landed on a closed stderr (`2>&-`) would take the job's messages into
// the protocol.
constexpr int kSocketFd = 3;

std::mutex offeredMutex;
std::optional<fs::path> offeredExecutable;

std::optional<fs::path> offered() {
  const std::lock_guard lock(offeredMutex);
  return offeredExecutable;
}

// send() and recv() whole buffers; false when the other end is gone. MSG_NOSIGNAL: a writer
// that died must not take the caller down with SIGPIPE.
bool sendAll(int socket, const void* data, size_t size) {
  const auto* bytes = static_cast<const char*>(data);
  while (size > 0) {
    const ssize_t sent = ::send(socket, bytes, size, MSG_NOSIGNAL);
    if (sent < 0 && errno == EINTR) continue;
    if (sent <= 0) return false;
    bytes += sent;
    size -= static_cast<size_t>(sent);
  }
  return true;
}

bool receiveAll(int socket, void* data, size_t size) {
  auto* bytes = static_cast<char*>(data);
  while (size > 0) {
    const ssize_t got = ::recv(socket, bytes, size, 0);
    if (got < 0 && errno == EINTR) continue;
    if (got <= 0) return false;
    bytes += got;
    size -= static_cast<size_t>(got);
  }
  return true;
}

bool sendMessage(int socket, const std::string& message) {
  const uint64_t size = message.size();
  return sendAll(socket, &size, sizeof size) && sendAll(socket, message.data(), message.size());
}

// nullopt when the other end closed before a whole message came; InternalError for a length
// no request or reply has (they are paths and messages).
std::optional<std::string> receiveMessage(int socket) {
  uint64_t size = 0;
  if (!receiveAll(socket, &size, sizeof size)) return std::nullopt;
  constexpr uint64_t kLongest = 1 << 20;
  if (size > kLongest)
    throw InternalError("internal error: image writer: a message of " + std::to_string(size) + " bytes");
  std::string message(static_cast<size_t>(size), '\0');
  if (!receiveAll(socket, message.data(), message.size())) return std::nullopt;
  return message;
}

template <typename Number>
std::optional<Number> parseNumber(const char* text) {
  Number value{};
  const char* end = text + std::strlen(text);
  const auto [rest, error] = std::from_chars(text, end, value);
  if (error != std::errc() || rest != end) return std::nullopt;
  return value;
}

// The codes' buffer of a request's depth and size (made ready before the request comes).
void sizeCodes(DisplayCodes& codes, int bits, size_t values) {
  codes.bits = bits;
  if (bits == 16) {
    codes.words.resize(values);
    codes.bytes.clear();
  } else {
    codes.bytes.resize(values);
    codes.words.clear();
  }
}

// The writer's answer to the one request read from `socket`, its codes into `codes`.
WriterReply serveRequest(int socket, const std::exception_ptr& loadError, DisplayCodes& codes, bool& parentGone) {
  try {
    const std::optional<std::string> header = receiveMessage(socket);
    if (!header) {
      parentGone = true;
      return {};
    }
    const DisplayImageRequest request = decodeRequest(*header);
    codes.width = request.width;
    codes.height = request.height;
    sizeCodes(codes, request.displayBits, request.pixelValues());
    void* payload = request.displayBits == 16 ? static_cast<void*>(codes.words.data()) : codes.bytes.data();
    if (!receiveAll(socket, payload, request.payloadBytes())) {
      parentGone = true;
      return {};
    }
    if (loadError) std::rethrow_exception(loadError);
    const DisplayTransform display{{}, request.colorSpace, request.encoding};
    writeDisplayCodes(request.path, codes, display, request.metadata);
    return {};
  } catch (...) {
    return replyForException(std::current_exception());
  }
}

// "killed by signal 9", "exit status 3": how the writer ended, reaped here.
std::string describeEnd(pid_t pid) {
  int status = 0;
  pid_t reaped = 0;
  do {
    reaped = ::waitpid(pid, &status, 0);
  } while (reaped < 0 && errno == EINTR);
  if (reaped != pid) return "its end unknown";
  if (WIFSIGNALED(status)) return "killed by signal " + std::to_string(WTERMSIG(status));
  return "exit status " + std::to_string(WEXITSTATUS(status));
}

// A writer that died while writing leaves its AtomicFile's temporary file ("a.tmp-k3x9q2.png"):
// those of `finalPath` made since `since` go (an older one may be another job's).
void removeTemporariesSince(const fs::path& finalPath, fs::file_time_type since) {
  const fs::path folder = finalPath.parent_path().empty() ? fs::path(".") : finalPath.parent_path();
  const std::string pattern = temporarySibling(finalPath, "XXXXXX").filename().string();
  const size_t suffixAt = pattern.find("XXXXXX");
  std::error_code ec;
  for (const fs::directory_entry& entry : fs::directory_iterator(folder, ec)) {
    const std::string name = entry.path().filename().string();
    if (name.size() != pattern.size() || name.compare(0, suffixAt, pattern, 0, suffixAt) != 0 ||
        name.compare(suffixAt + 6, std::string::npos, pattern, suffixAt + 6, std::string::npos) != 0)
      continue;
    std::error_code timeError;
    if (entry.last_write_time(timeError) >= since && !timeError) fs::remove(entry.path(), timeError);
  }
}

}  // namespace

void offerImageWriterProcess(fs::path executable) {
  const std::lock_guard lock(offeredMutex);
  if (executable.empty()) offeredExecutable.reset();
  else offeredExecutable = std::move(executable);
}

int serveImageWriterProcess(int argc, char** argv) {
  const std::optional<pid_t> parent = argc == 5 ? parseNumber<pid_t>(argv[2]) : std::nullopt;
  const std::optional<size_t> pixels = argc == 5 ? parseNumber<size_t>(argv[3]) : std::nullopt;
  const std::optional<int> bits = argc == 5 ? parseNumber<int>(argv[4]) : std::nullopt;
  if (!parent || !pixels || !bits || (*bits != 8 && *bits != 16)) {
    std::fprintf(stderr, "fracaleido: error: %s: only `fracaleido still` starts this, with a socket as descriptor 3\n",
                 kImageWriterProcessFlag.data());
    return 2;
  }
  // Gone with the job: killed when the thread that started it ends, and not started at all for
  // a job already gone. Nothing it might run itself inherits the socket.
  ::prctl(PR_SET_PDEATHSIG, SIGKILL);
  if (::getppid() != *parent) return 0;
  ::fcntl(kSocketFd, F_SETFD, FD_CLOEXEC);

  // The load first, then the codes' buffer (its pages faulted in by the zeroing), one after
  // the other, so that address-space work never runs on two threads at once (header comment).
  std::exception_ptr loadError;
  try {
    mediaApi();
  } catch (...) {
    loadError = std::current_exception();
  }
  DisplayCodes codes;
  sizeCodes(codes, *bits, *pixels * 3);

  bool parentGone = false;
  WriterReply reply = serveRequest(kSocketFd, loadError, codes, parentGone);
  rusage usage{};
  if (::getrusage(RUSAGE_SELF, &usage) == 0) reply.peakRssKiB = usage.ru_maxrss;
  if (!parentGone) sendMessage(kSocketFd, encodeReply(reply));
  ::close(kSocketFd);
  return 0;
}

std::unique_ptr<ImageWriterProcess> ImageWriterProcess::start(size_t pixels, int bits) {
  const std::optional<fs::path> executable = offered();
  if (!executable) return nullptr;
  if (const char* choice = std::getenv("FRACALEIDO_IMAGE_WRITER_PROCESS"); choice && std::string(choice) == "0")
    return nullptr;

  int ends[2];
  if (::socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, ends) != 0) return nullptr;
  // Both ends above 3: the parent's clear of the standard streams, the child's moved to 3 by
  // the spawn from another number, so that the dup2 clears close-on-exec.
  const int parentEnd = ::fcntl(ends[0], F_DUPFD_CLOEXEC, kSocketFd + 1);
  const int childEnd = ::fcntl(ends[1], F_DUPFD_CLOEXEC, kSocketFd + 1);
  ::close(ends[0]);
  ::close(ends[1]);
  if (parentEnd < 0 || childEnd < 0) {
    if (parentEnd >= 0) ::close(parentEnd);
    if (childEnd >= 0) ::close(childEnd);
    return nullptr;
  }

  const std::string program = executable->string(), flag(kImageWriterProcessFlag);
  const std::string parentPid = std::to_string(::getpid()), pixelCount = std::to_string(pixels);
  const std::string depth = std::to_string(bits == 16 ? 16 : 8);
  std::vector<char*> argv = {const_cast<char*>(program.c_str()), const_cast<char*>(flag.c_str()),
                             const_cast<char*>(parentPid.c_str()), const_cast<char*>(pixelCount.c_str()),
                             const_cast<char*>(depth.c_str()), nullptr};
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, childEnd, kSocketFd);
  // No signal blocked, whatever this thread blocks (a job's stop signals, for instance).
  posix_spawnattr_t attributes;
  posix_spawnattr_init(&attributes);
  sigset_t none;
  sigemptyset(&none);
  posix_spawnattr_setsigmask(&attributes, &none);
  posix_spawnattr_setflags(&attributes, POSIX_SPAWN_SETSIGMASK);
  pid_t pid = 0;
  const int spawned = ::posix_spawn(&pid, program.c_str(), &actions, &attributes, argv.data(), environ);
  posix_spawnattr_destroy(&attributes);
  posix_spawn_file_actions_destroy(&actions);
  ::close(childEnd);
  if (spawned != 0) {
    ::close(parentEnd);
    return nullptr;
  }
  return std::unique_ptr<ImageWriterProcess>(new ImageWriterProcess(pid, parentEnd, fs::file_time_type::clock::now()));
}

ImageWriterProcess::~ImageWriterProcess() {
  ::close(socket_);
  if (reaped_) return;
  // Reaped without waiting: after its answer the writer only exits, and the job need not
  // wait for the kernel to take it down. Left to init if no thread can be had.
  if (::waitpid(pid_, nullptr, WNOHANG) != 0) return;
  try {
    std::thread([pid = pid_] {
      while (::waitpid(pid, nullptr, 0) < 0 && errno == EINTR) {
      }
    }).detach();
  } catch (const std::system_error&) {
  }
}

bool ImageWriterProcess::writeImage(const fs::path& path, const FrameBuffers& frame, const ImageWriteSettings& settings) {
  if (asked_) throw InternalError("internal error: ImageWriterProcess::writeImage: a writer writes one image");
  asked_ = true;
  const std::optional<ImageFormat> format = imageFormatForPath(path);
  if (!format || *format == ImageFormat::Exr)
    throw InternalError("internal error: ImageWriterProcess: '" + path.string() + "' is not a PNG, TIFF or JPEG");
  checkDisplayBits(*format, settings.displayBits);
  const size_t pixels = frame.pixelCount();
  if (frame.width < 1 || frame.height < 1 || frame.rgba.size() != 4 * pixels ||
      !(frame.background.empty() || frame.background.size() == 3 * pixels))
    throw InternalError("internal error: writeImage: buffer sizes do not match " + std::to_string(frame.width) + "x" +
                        std::to_string(frame.height));
  // Encoded and quantised here, on this process's idle cores, so that a quarter of the float
  // frame's bytes cross (1280x720: 2.8 MB) into a quarter of the writer's memory.
  const DisplayCodes codes = quantiseDisplayFrame(toDisplayFrame(frame, settings.backgroundLinear, settings.display),
                                                  displayBitsOf(*format, settings.displayBits));
  DisplayImageRequest request;
  request.path = path;
  request.width = codes.width;
  request.height = codes.height;
  request.colorSpace = settings.display.colorSpace;
  request.encoding = settings.display.encoding;
  request.displayBits = codes.bits;
  request.metadata = settings.metadata;
  const void* payload = codes.bits == 16 ? static_cast<const void*>(codes.words.data()) : codes.bytes.data();
  std::optional<std::string> answer;
  if (sendMessage(socket_, encodeRequest(request)) && sendAll(socket_, payload, request.payloadBytes()))
    answer = receiveMessage(socket_);
  if (!answer) {
    endedWithoutAnswer_ = describeEnd(pid_);
    reaped_ = true;
    removeTemporariesSince(path, started_ - std::chrono::seconds(1));
    return false;
  }
  const WriterReply reply = decodeReply(*answer);
  peakRssKiB_ = reply.peakRssKiB;
  rethrowReply(reply);
  return true;
}

}  // namespace fracaleido::output
