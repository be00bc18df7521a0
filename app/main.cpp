#include <sys/auxv.h>

#include <cstdio>
#include <cstdlib>
#include <iostream>

#include "cli.h"
#include "gpu/driver_filter.h"
#include "output/image_writer_process.h"
#include "output/media_library.h"

namespace {

// Everything is written and closed by now (files are committed before their jobs return), so
// the exit skips the teardown: the destructors of some 270 shared libraries and the media
// plug-in's thread pools took 20-25 ms of a 0.7 s `still` (issue 8). Sanitizer builds exit
// normally, as LeakSanitizer checks at exit.
int leave(int code) {
#if defined(__SANITIZE_ADDRESS__)
  fracaleido::output::finishLoadingMedia();  // before exit() runs the libraries' destructors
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
  // A still's image writer (output/image_writer_process.h): this executable, started by itself.
  if (argc > 1 && argv[1] == fracaleido::output::kImageWriterProcessFlag)
    return leave(fracaleido::output::serveImageWriterProcess(argc, argv));
  // Only when this executable is the program the kernel started: run through the dynamic
  // loader (`ld.so fracaleido ...`, AT_BASE 0), /proc/self/exe is the loader.
  if (getauxval(AT_BASE) != 0) fracaleido::output::offerImageWriterProcess("/proc/self/exe");
  // Before any thread exists (setenv): the Vulkan loader skips the drivers that need a DRM
  // render node on a machine without one (gpu/driver_filter.h).
  fracaleido::gpu::skipDriversWithoutDevices();
  return leave(fracaleido::cli::run(argc, argv));
}
