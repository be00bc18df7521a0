#include "output/atomic_file.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <random>
#include <string_view>
#include <utility>

#include "core/errors.h"

namespace fracaleido::output {
namespace {

namespace fs = std::filesystem;

constexpr int kCreateAttempts = 16;  // collisions of 36^6 names are rare; retrying is cheap
constexpr int kSuffixLength = 6;

std::string randomSuffix() {
  static constexpr char kAlphabet[] = "0123456789abcdefghijklmnopqrstuvwxyz";
  // One generator per thread: sinks may write frames from several threads.
  thread_local std::mt19937_64 random{std::random_device{}()};
  std::uniform_int_distribution<size_t> pick(0, sizeof(kAlphabet) - 2);
  std::string suffix(kSuffixLength, '0');
  for (char& c : suffix) c = kAlphabet[pick(random)];
  return suffix;
}

std::string quoted(const fs::path& path) { return "'" + path.string() + "'"; }

[[noreturn]] void throwSystemError(const std::string& what, int error) {
  throw Failure(what + ": " + std::strerror(error));
}

// O_EXCL reserves the name, so two writers (threads, farm nodes sharing a folder) never
// share a temporary file. Mode 0666 lets the umask decide, as for any other new file.
// Returns 0 on success, else the errno.
int createExclusive(const fs::path& path) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
  if (fd < 0) return errno;
  ::close(fd);
  return 0;
}

// The writer closed the file, but its data may still sit in the page cache; without this a
// crash right after the rename can leave a final name on an empty file on some file systems.
int flushToDisk(const fs::path& path) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return errno;
  const int result = ::fsync(fd) == 0 ? 0 : errno;
  ::close(fd);
  return result;
}

}  // namespace

fs::path temporarySibling(const fs::path& finalPath, const std::string& suffix) {
  fs::path name = finalPath.stem();
  name += ".tmp-" + suffix;
  name += finalPath.extension();
  return finalPath.parent_path() / name;
}

void checkOutputFolder(const fs::path& folder, const std::string& flag) {
  const fs::path where = folder.empty() ? fs::path(".") : folder;
  std::error_code ec;
  if (!fs::exists(where, ec)) throw UsageError(flag, "the folder " + quoted(folder) + " does not exist");
  if (!fs::is_directory(where, ec)) throw UsageError(flag, quoted(folder) + " is not a folder");
  // An unnamed file first: a process killed right here leaves nothing behind. Where the file
  // system has no O_TMPFILE, a named probe, removed at once.
  const int unnamed = ::open(where.c_str(), O_TMPFILE | O_WRONLY | O_CLOEXEC, 0600);
  int error = unnamed >= 0 ? 0 : errno;
  if (unnamed >= 0) ::close(unnamed);
  if (error == EOPNOTSUPP || error == EISDIR || error == EINVAL) {
    error = EEXIST;
    fs::path probe;
    for (int attempt = 0; attempt < kCreateAttempts && error == EEXIST; ++attempt) {
      probe = where / (".fracaleido-probe-" + randomSuffix());
      error = createExclusive(probe);
    }
    if (error == 0) ::unlink(probe.c_str());
  }
  if (error != 0)
    throw UsageError(flag, "cannot create files in the folder " + quoted(folder) + ": " + std::strerror(error));
}

AtomicFile::AtomicFile(fs::path finalPath) : finalPath_(std::move(finalPath)) {
  int error = EEXIST;
  for (int attempt = 0; attempt < kCreateAttempts && error == EEXIST; ++attempt) {
    tempPath_ = temporarySibling(finalPath_, randomSuffix());
    error = createExclusive(tempPath_);
  }
  if (error != 0) {
    const fs::path failed = tempPath_;
    tempPath_.clear();  // nothing of ours to remove
    throwSystemError("cannot write " + quoted(finalPath_) + ": cannot create " + quoted(failed), error);
  }
}

AtomicFile::~AtomicFile() { removeTemp(); }

AtomicFile::AtomicFile(AtomicFile&& other) noexcept
    : finalPath_(std::move(other.finalPath_)), tempPath_(std::exchange(other.tempPath_, {})) {}

AtomicFile& AtomicFile::operator=(AtomicFile&& other) noexcept {
  if (this != &other) {
    removeTemp();
    finalPath_ = std::move(other.finalPath_);
    tempPath_ = std::exchange(other.tempPath_, {});
  }
  return *this;
}

void AtomicFile::commit() {
  if (tempPath_.empty()) throw InternalError("internal error: AtomicFile::commit() called twice or after a move");
  if (const int error = flushToDisk(tempPath_); error != 0)
    throwSystemError("cannot write " + quoted(finalPath_) + ": cannot flush " + quoted(tempPath_), error);
  // POSIX rename() replaces an existing target atomically: readers see the old file or the
  // new one, never a mixture.
  if (std::rename(tempPath_.c_str(), finalPath_.c_str()) != 0) {
    const int error = errno;  // before anything else can touch errno
    throwSystemError("cannot write " + quoted(finalPath_) + ": cannot rename " + quoted(tempPath_) + " onto it", error);
  }
  tempPath_.clear();
}

void AtomicFile::removeTemp() noexcept {
  if (tempPath_.empty()) return;
  ::unlink(tempPath_.c_str());
  tempPath_.clear();
}

void refuseToReplace(const std::filesystem::path& path, bool overwrite) {
  std::error_code error;
  const std::filesystem::file_status status = std::filesystem::symlink_status(path, error);
  if (!overwrite && !error && std::filesystem::exists(status))
    throw UsageError("-o", "'" + path.string() + "' already exists: give --overwrite to replace it");
}

void writeTextFileAtomically(const std::filesystem::path& finalPath, std::string_view text) {
  AtomicFile file(finalPath);
  {
    std::ofstream out(file.tempPath(), std::ios::binary | std::ios::trunc);
    out << text;
    if (!out.flush()) throw Failure("cannot write " + quoted(finalPath) + " (disk full?)");
  }
  file.commit();
}

}  // namespace fracaleido::output
