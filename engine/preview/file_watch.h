#pragma once
// Calls back when a file is saved (inotify on its folder: editors that save by writing a new
// file and renaming it over the old one replace the file, so a watch on the file itself would
// go silent after the first save).
#include <filesystem>
#include <functional>
#include <thread>

namespace fracaleido::preview {

class FileWatch {
 public:
  // Starts watching; `changed` runs on the watch's own thread. Failure when inotify refuses.
  FileWatch(const std::filesystem::path& file, std::function<void()> changed);
  ~FileWatch();  // stops the thread
  FileWatch(const FileWatch&) = delete;
  FileWatch& operator=(const FileWatch&) = delete;

 private:
  void run();

  std::string name_;
  std::function<void()> changed_;
  int inotify_ = -1;
  int stop_ = -1;  // an eventfd that wakes the thread to end
  std::thread thread_;
};

}  // namespace fracaleido::preview
