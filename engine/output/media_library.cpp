#include "output/media_library.h"

#include <cstdlib>
#include <mutex>
#include <string>
#include <thread>

#include "core/errors.h"
#include "output/media_blob.h"
#include "output/media_opening.h"

namespace fracaleido::output {
namespace {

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

  // Waits for a load that was started; nothing if none was (called by the main thread at exit).
  void finish() {
    if (thread_.joinable()) std::call_once(joined_, [this] { thread_.join(); });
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
    if (chosen && *chosen) return openPluginFile(chosen, chosen);
    return openEmbedded();
  }

  // The copy inside the executable (media_blob.h): from memory, else from a temporary file.
  static const MediaApi* openEmbedded() {
#ifdef FRACALEIDO_NO_EMBEDDED_MEDIA
    throw Failure("this build has no media plug-in inside it (a fuzzing build); set FRACALEIDO_MEDIA_PLUGIN");
#else
    // Its libraries first, one at a time and leaves first (tools/cmake/MediaLoadOrder.cmake):
    // a quarter less loader time than one dlopen of the plug-in, 0.33-0.46 -> 0.25-0.34 s.
    openLibrariesInOrder(embeddedMediaLoadOrder());
    std::string fromMemory;
    try {
      return openPluginBytes(embeddedMediaPlugin(), PluginCarrier::MemoryFile);
    } catch (const Failure& e) {
      fromMemory = e.what();
    }
    try {
      return openPluginBytes(embeddedMediaPlugin(), PluginCarrier::TemporaryFile);
    } catch (const Failure& e) {
      throw Failure("cannot load the media plug-in built into fracaleido: from memory: " + fromMemory +
                    "; from a temporary file: " + e.what());
    }
#endif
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

void finishLoadingMedia() { loader().finish(); }

}  // namespace fracaleido::output
