#include <cstdio>
#include <cstdlib>
#include <iostream>

#include "cli.h"
#include "gpu/driver_filter.h"

int main(int argc, char** argv) {
  // Before any thread exists (setenv): the Vulkan loader skips the drivers that need a DRM
  // render node on a machine without one (gpu/driver_filter.h).
  fracaleido::gpu::skipDriversWithoutDevices();
  const int code = fracaleido::cli::run(argc, argv);
  // Everything is written and closed by now (files are committed before their jobs return), so
  // the exit skips the teardown: the destructors of some 270 shared libraries and the media
  // plug-in's thread pools took 20-25 ms of a 0.7 s `still` (issue 8). Sanitizer builds exit
  // normally, as LeakSanitizer checks at exit.
#if defined(__SANITIZE_ADDRESS__)
  return code;
#else
  std::cout.flush();
  std::cerr.flush();
  std::fflush(nullptr);
  std::_Exit(code);
#endif
}
