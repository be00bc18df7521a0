#include "output/media_library.h"

#include <dlfcn.h>
#include <sys/mman.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <mutex>
#include <span>
#include <string>
#include <thread>

#include "core/errors.h"
#include "core/version.h"
#include "output/media_blob.h"

namespace fracaleido::output {
namespace {

constexpr const char* kPluginFile = "fracaleido-media.so";

// One per process: the thread that opens the plug-in and what it found.
class MediaLoader {
 public:
  // A process that started a load and never asked for it (an error before the first write)
  // waits for it here: exit() must not unmap libraries another thread is still opening.
  ~MediaLoader() {
    if (thread_.joinable()) thread_.join();
  }

  void start() {
    std::call_once(started_, [this] { thread_ = std::thread([this] { load(); }); });
  }

  const MediaApi& api() {
    start();
    std::call_once(joined_, [this] { thread_.join(); });
    if (!api_) throw Failure(error_);
    return *api_;
  }

 private:
  void load() noexcept {
    try {
      api_ = open();
    } catch (const std::exception& e) {
      error_ = e.what();
    }
  }

  static const MediaApi* open() {
    const char* chosen = std::getenv("FRACALEIDO_MEDIA_PLUGIN");
    if (chosen && *chosen) return openFile(chosen, chosen);
    return openEmbedded();
  }

  // The copy inside the executable (media_blob.h), through a memory file: dlopen wants a path,
  // and /proc/self/fd/N is one without touching the disk.
  static const MediaApi* openEmbedded() {
#ifdef FRACALEIDO_NO_EMBEDDED_MEDIA
    throw Failure("this build has no media plug-in inside it (a fuzzing build); set FRACALEIDO_MEDIA_PLUGIN");
#else
    const std::span<const unsigned char> bytes = embeddedMediaPlugin();
    const std::string where = "cannot load the media plug-in built into fracaleido: ";
    const int fd = memfd_create(kPluginFile, MFD_CLOEXEC);
    if (fd < 0) throw Failure(where + "memfd_create: " + std::strerror(errno));
    size_t written = 0;
    while (written < bytes.size()) {
      const ssize_t n = ::write(fd, bytes.data() + written, bytes.size() - written);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) {
        const int error = n < 0 ? errno : EIO;
        ::close(fd);
        throw Failure(where + "writing it to memory: " + std::strerror(error));
      }
      written += static_cast<size_t>(n);
    }
    // The mapping dlopen makes keeps the memory file alive after the descriptor is closed.
    const MediaApi* api = openFile("/proc/self/fd/" + std::to_string(fd), "built into fracaleido");
    ::close(fd);
    return api;
#endif
  }

  // `name` is the file as messages call it.
  static const MediaApi* openFile(const std::string& path, const std::string& name) {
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

  std::once_flag started_, joined_;
  std::thread thread_;
  const MediaApi* api_ = nullptr;
  std::string error_;
};

MediaLoader& loader() {
  static MediaLoader instance;
  return instance;
}

}  // namespace

void startLoadingMedia() { loader().start(); }

const MediaApi& mediaApi() { return loader().api(); }

}  // namespace fracaleido::output
