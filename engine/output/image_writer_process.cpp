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
#include <charconv>
#include <cstdlib>
#include <cstring>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "core/errors.h"
#include "output/media_library.h"
#include "output/writer_messages.h"

namespace fracaleido::output {
namespace {

// Where the writer process finds its end of the socket.
constexpr int kSocketFd = 3;

std::mutex offeredMutex;
std::optional<std::filesystem::path> offeredExecutable;

std::optional<std::filesystem::path> offered() {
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

// nullopt when the other end closed before a whole message came.
std::optional<std::string> receiveMessage(int socket) {
  uint64_t size = 0;
  if (!receiveAll(socket, &size, sizeof size)) return std::nullopt;
  constexpr uint64_t kLongest = 1 << 20;  // requests and replies are paths and messages
  if (size > kLongest) return std::nullopt;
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

// The writer's answer to one request read from `socket`, its pixels into `rgb`.
WriterReply serveRequest(int socket, const std::exception_ptr& loadError, std::vector<float>& rgb, bool& parentGone) {
  const std::optional<std::string> header = receiveMessage(socket);
  if (!header) {
    parentGone = true;
    return {};
  }
  try {
    const DisplayImageRequest request = decodeRequest(*header);
    rgb.resize(request.pixelValues());
    if (!receiveAll(socket, rgb.data(), rgb.size() * sizeof(float))) {
      parentGone = true;
      return {};
    }
    if (loadError) std::rethrow_exception(loadError);
    const DisplayFrame frame{request.width, request.height, std::move(rgb)};
    const DisplayTransform display{{}, request.colorSpace, request.encoding};
    writeDisplayImage(request.path, frame, display, request.displayBits, request.metadata);
    return {};
  } catch (...) {
    return replyForException(std::current_exception());
  }
}

}  // namespace

void offerImageWriterProcess(std::filesystem::path executable) {
  const std::lock_guard lock(offeredMutex);
  if (executable.empty()) offeredExecutable.reset();
  else offeredExecutable = std::move(executable);
}

int serveImageWriterProcess(int argc, char** argv) {
  if (argc != 4) return 2;
  const std::optional<pid_t> parent = parseNumber<pid_t>(argv[2]);
  const std::optional<size_t> pixels = parseNumber<size_t>(argv[3]);
  if (!parent || !pixels) return 2;
  // Gone with the job: killed when the parent ends, and not started at all for one already gone.
  prctl(PR_SET_PDEATHSIG, SIGKILL);
  if (getppid() != *parent) return 0;

  // The load first, then the frame's buffer (its pages faulted in by the zeroing), one after
  // the other: this process's address-space work on one thread at a time (header comment).
  std::exception_ptr loadError;
  try {
    mediaApi();
  } catch (...) {
    loadError = std::current_exception();
  }
  std::vector<float> rgb(*pixels * 3);

  bool parentGone = false;
  WriterReply reply = serveRequest(kSocketFd, loadError, rgb, parentGone);
  rusage usage{};
  if (getrusage(RUSAGE_SELF, &usage) == 0) reply.peakRssKiB = usage.ru_maxrss;
  if (!parentGone) sendMessage(kSocketFd, encodeReply(reply));
  ::close(kSocketFd);
  return 0;
}

std::unique_ptr<ImageWriterProcess> ImageWriterProcess::start(size_t pixels) {
  const std::optional<std::filesystem::path> executable = offered();
  if (!executable) return nullptr;
  if (const char* choice = std::getenv("FRACALEIDO_IMAGE_WRITER_PROCESS"); choice && std::string(choice) == "0")
    return nullptr;

  int ends[2];
  if (::socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, ends) != 0) return nullptr;
  // The child's end is moved to descriptor 3 by the spawn; from a number other than 3, so that
  // the dup2 clears close-on-exec whatever socketpair returned.
  const int childEnd = ::fcntl(ends[1], F_DUPFD_CLOEXEC, kSocketFd + 1);
  ::close(ends[1]);
  if (childEnd < 0) {
    ::close(ends[0]);
    return nullptr;
  }

  const std::string program = executable->string(), flag(kImageWriterProcessFlag);
  const std::string parentPid = std::to_string(::getpid()), pixelCount = std::to_string(pixels);
  std::vector<char*> argv = {const_cast<char*>(program.c_str()), const_cast<char*>(flag.c_str()),
                             const_cast<char*>(parentPid.c_str()), const_cast<char*>(pixelCount.c_str()), nullptr};
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, childEnd, kSocketFd);
  pid_t pid = 0;
  const int spawned = ::posix_spawn(&pid, program.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  ::close(childEnd);
  if (spawned != 0) {
    ::close(ends[0]);
    return nullptr;
  }
  return std::unique_ptr<ImageWriterProcess>(new ImageWriterProcess(pid, ends[0]));
}

ImageWriterProcess::~ImageWriterProcess() {
  ::close(socket_);
  // Reaped without waiting: after its answer the writer only exits, and the job need not
  // wait for the kernel to take it down.
  if (::waitpid(pid_, nullptr, WNOHANG) == 0) std::thread([pid = pid_] { ::waitpid(pid, nullptr, 0); }).detach();
}

bool ImageWriterProcess::writeImage(const std::filesystem::path& path, const FrameBuffers& frame,
                                    const ImageWriteSettings& settings) {
  const DisplayFrame display = toDisplayFrame(frame, settings.backgroundLinear, settings.display);
  DisplayImageRequest request;
  request.path = path;
  request.width = display.width;
  request.height = display.height;
  request.colorSpace = settings.display.colorSpace;
  request.encoding = settings.display.encoding;
  request.displayBits = settings.displayBits;
  request.metadata = settings.metadata;
  if (display.rgb.size() != request.pixelValues())
    throw InternalError("ImageWriterProcess: " + std::to_string(display.rgb.size()) + " values for " +
                        std::to_string(display.width) + "x" + std::to_string(display.height) + " RGB");
  if (!sendMessage(socket_, encodeRequest(request)) ||
      !sendAll(socket_, display.rgb.data(), display.rgb.size() * sizeof(float)))
    return false;
  const std::optional<std::string> answer = receiveMessage(socket_);
  if (!answer) return false;
  const WriterReply reply = decodeReply(*answer);
  peakRssKiB_ = reply.peakRssKiB;
  rethrowReply(reply);
  return true;
}

}  // namespace fracaleido::output
