#include "output/media_opening.h"

#include <dlfcn.h>
#include <fcntl.h>
#include <sys/mman.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>

#include "core/errors.h"
#include "core/version.h"

namespace fracaleido::output {
namespace {

constexpr const char* kPluginFile = "fracaleido-media.so";

void writeAll(int fd, std::span<const unsigned char> bytes, const std::string& what) {
  size_t written = 0;
  while (written < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + written, bytes.size() - written);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) throw Failure(what + ": " + std::strerror(n < 0 ? errno : EIO));
    written += static_cast<size_t>(n);
  }
}

// Closes the descriptor (and removes the file, if it has a name) when it goes out of scope.
// The mapping dlopen made keeps the library's pages alive without either.
struct Carrier {
  int fd = -1;
  std::string path;  // a temporary file's name; empty for a memory file
  ~Carrier() {
    if (fd >= 0) ::close(fd);
    if (!path.empty()) ::unlink(path.c_str());
  }
};

}  // namespace

const MediaApi* openPluginBytes(std::span<const unsigned char> bytes, PluginCarrier carrier) {
  Carrier file;
  std::string path;
  if (carrier == PluginCarrier::MemoryFile) {
    file.fd = memfd_create(kPluginFile, MFD_CLOEXEC);
    if (file.fd < 0) throw Failure(std::string("memfd_create: ") + std::strerror(errno));
    writeAll(file.fd, bytes, "writing it to memory");
    path = "/proc/self/fd/" + std::to_string(file.fd);
  } else {
    std::error_code error;
    const std::filesystem::path folder = std::filesystem::temp_directory_path(error);
    std::string name = ((error ? std::filesystem::path("/tmp") : folder) / "fracaleido-media-XXXXXX.so").string();
    file.fd = mkostemps(name.data(), 3, O_CLOEXEC);
    if (file.fd < 0) throw Failure("cannot create '" + name + "': " + std::strerror(errno));
    file.path = name;
    writeAll(file.fd, bytes, "writing '" + name + "'");
    path = name;
  }
  return openPluginFile(path, path);
}

int openLibrariesInOrder(std::string_view sonames) {
  int opened = 0;
  while (!sonames.empty()) {
    const size_t end = std::min(sonames.find('\n'), sonames.size());
    const std::string soname(sonames.substr(0, end));
    sonames.remove_prefix(std::min(end + 1, sonames.size()));
    if (soname.empty()) continue;
    // Never closed, like the plug-in that needs them. RTLD_NOW: a library that cannot bind
    // all its symbols on its own (one that leans on a sibling it does not name) fails here
    // instead of later, and the plug-in's load takes it with its whole scope.
    if (dlopen(soname.c_str(), RTLD_NOW | RTLD_LOCAL)) {
      ++opened;
    } else {
      dlerror();  // clears the message, so that the plug-in's own failure is the one read
    }
  }
  return opened;
}

const MediaApi* openPluginFile(const std::string& path, const std::string& name) {
  const std::string where = "cannot load the media plug-in '" + name + "': ";
  // Never closed: OpenImageIO and libav keep process-wide state until exit.
  void* library = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!library) throw Failure(where + dlerror());
  const auto entry = reinterpret_cast<MediaEntryPoint>(dlsym(library, kMediaEntryPoint));
  if (!entry) throw Failure(where + "it has no " + kMediaEntryPoint);
  const MediaApi* api = entry();
  if (!api || api->apiVersion != kMediaApiVersion || !api->buildVersion || std::string(api->buildVersion) != kVersion)
    throw Failure(where + "it is from another build (version " +
                  (api && api->buildVersion ? api->buildVersion : "unknown") + ", table " +
                  std::to_string(api ? api->apiVersion : 0) + "; this is " + kVersion + ", table " +
                  std::to_string(kMediaApiVersion) + ")");
  return api;
}

}  // namespace fracaleido::output
