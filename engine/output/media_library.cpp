#include "output/media_library.h"

#include <dlfcn.h>

#include <cstdlib>
#include <mutex>
#include <string>
#include <system_error>
#include <thread>

#include "core/errors.h"
#include "core/version.h"

namespace fracaleido::output {
namespace {

namespace fs = std::filesystem;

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
    const std::vector<fs::path> candidates = mediaPluginCandidates();
    const fs::path* found = nullptr;
    for (const fs::path& candidate : candidates) {
      std::error_code ignored;
      if (fs::exists(candidate, ignored)) {
        found = &candidate;
        break;
      }
    }
    if (!found) {
      std::string looked;
      for (const fs::path& candidate : candidates) looked += (looked.empty() ? "" : ", ") + candidate.string();
      throw Failure("cannot find the media plug-in " + std::string(kPluginFile) +
                    " (it writes and reads images and video); looked for " + looked);
    }
    const std::string where = "cannot load the media plug-in '" + found->string() + "': ";
    // Never closed: OpenImageIO and libav keep process-wide state until exit.
    void* library = dlopen(found->c_str(), RTLD_NOW | RTLD_LOCAL);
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

std::vector<fs::path> mediaPluginCandidates() {
  if (const char* chosen = std::getenv("FRACALEIDO_MEDIA_PLUGIN"); chosen && *chosen) return {fs::path(chosen)};
  std::vector<fs::path> candidates;
  std::error_code error;
  const fs::path executable = fs::read_symlink("/proc/self/exe", error);
  if (!error) candidates.push_back(executable.parent_path() / ".." / "lib" / "fracaleido" / kPluginFile);
#ifdef FRACALEIDO_MEDIA_BUILD_PATH
  candidates.emplace_back(FRACALEIDO_MEDIA_BUILD_PATH);
#endif
  return candidates;
}

}  // namespace fracaleido::output
