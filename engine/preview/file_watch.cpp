#include "preview/file_watch.h"

#include <poll.h>
#include <sys/eventfd.h>
#include <sys/inotify.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "core/errors.h"

namespace fracaleido::preview {

FileWatch::FileWatch(const std::filesystem::path& file, std::function<void()> changed)
    : name_(file.filename().string()), changed_(std::move(changed)) {
  const std::filesystem::path folder = file.parent_path().empty() ? "." : file.parent_path();
  inotify_ = ::inotify_init1(IN_CLOEXEC | IN_NONBLOCK);
  stop_ = ::eventfd(0, EFD_CLOEXEC | EFD_NONBLOCK);
  if (inotify_ < 0 || stop_ < 0 || ::inotify_add_watch(inotify_, folder.c_str(), IN_CLOSE_WRITE | IN_MOVED_TO) < 0) {
    const std::string reason = std::strerror(errno);
    if (inotify_ >= 0) ::close(inotify_);
    if (stop_ >= 0) ::close(stop_);
    throw Failure("cannot watch '" + folder.string() + "' for saves: " + reason);
  }
  thread_ = std::thread([this] { run(); });
}

FileWatch::~FileWatch() {
  const uint64_t one = 1;
  [[maybe_unused]] const ssize_t written = ::write(stop_, &one, sizeof one);
  thread_.join();
  ::close(inotify_);
  ::close(stop_);
}

void FileWatch::run() {
  alignas(inotify_event) char buffer[4096];
  pollfd fds[2] = {{inotify_, POLLIN, 0}, {stop_, POLLIN, 0}};
  while (true) {
    if (::poll(fds, 2, -1) < 0) {
      if (errno == EINTR) continue;
      return;
    }
    if (fds[1].revents) return;
    bool ours = false;
    ssize_t length;
    while ((length = ::read(inotify_, buffer, sizeof buffer)) > 0) {
      for (char* p = buffer; p < buffer + length;) {
        const auto* event = reinterpret_cast<const inotify_event*>(p);
        if (event->len > 0 && name_ == event->name) ours = true;
        p += sizeof(inotify_event) + event->len;
      }
    }
    if (ours) changed_();
  }
}

}  // namespace fracaleido::preview
