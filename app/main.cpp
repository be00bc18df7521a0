#include <cstdio>
#include <cstdlib>
#include <iostream>

#include "cli.h"
#include "gpu/driver_filter.h"

namespace {

// Everything is written and closed by now (files are committed before their jobs return), so
// the exit skips the teardown: the destructors of some 270 shared libraries and OpenImageIO's
// thread pools took a noticeable share of a `still` (docs/performance.md). Sanitizer builds
// exit normally, as LeakSanitizer checks at exit.
int leave(int code) {
#if defined(__SANITIZE_ADDRESS__)
  return code;
#else
  std::cout.flush();
  std::cerr.flush();
  std::fflush(nullptr);
  std::_Exit(code);
#endif
}

}  // namespace

int main(int argc, char** argv) {
  // Before any thread exists (setenv): the Vulkan loader skips the drivers that need a DRM
  // render node on a machine without one (gpu/driver_filter.h).
  fracaleido::gpu::skipDriversWithoutDevices();
  return leave(fracaleido::cli::run(argc, argv));
}
