#pragma once
// A still's image written by a second process of the same executable, which opens the media
// plug-in (media_api.h) from the first milliseconds of the job, beside the Vulkan context's
// creation instead of beside the frame.
//
// Why a process and not the loader thread (media_library.h) that render and sweep use: on the
// VMs this is measured on, address-space work (mmap, first touches, mprotect, munmap: what
// loading ~260 libraries is) of a process with another running thread pays for TLB shootdowns
// between its CPUs. Two threads of one process doing it at once took 3.8-4.6x as long as one
// alone, two processes 1.06-1.09x (tools/bench/probes, docs/performance.md "Loading beside the
// frame"). So the plug-in's load on a thread slows the frame's workers and crawls beside the
// driver's own loading, and starting it early made a still slower; in a process of its own it
// costs the frame little. A whole 1280x720 PNG still: see docs/performance.md.
//
// Only the display formats (PNG, TIFF, JPEG) go this way: their frame crosses as the file's
// codes, 3 bytes (or 3 words at 16 bits) a pixel, encoded by the caller's OCIO transform and
// quantised here (toDisplayFrame, quantiseDisplayFrame). An EXR's planes are 16 floats a
// pixel, fresh memory on both sides, and it stays in-process.
#include <sys/types.h>

#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <string_view>

#include "output/display_frame.h"
#include "output/image_writer.h"

namespace fracaleido::output {

// argv[1] of the writer process; app/main.cpp hands such a process to serveImageWriterProcess.
inline constexpr std::string_view kImageWriterProcessFlag = "--image-writer-process";

// Lets ImageWriterProcess::start run `executable` (the fracaleido executable, which answers
// kImageWriterProcessFlag). Without it nothing is started: a test binary or another program
// linking the engine must not run itself. An empty path withdraws the offer.
void offerImageWriterProcess(std::filesystem::path executable);

// The writer process's whole life: opens the plug-in, takes one request from the socket on
// descriptor 3, writes it, answers, returns the exit code (2, with a message, for arguments
// it was not started with). argv: the executable, kImageWriterProcessFlag, the parent's pid,
// the frame's pixel count and bits per channel (its buffer is made ready while the parent
// renders).
int serveImageWriterProcess(int argc, char** argv);

class ImageWriterProcess {
 public:
  // Starts the writer for a frame of `pixels` pixels, `bits` (8 or 16) per channel in the
  // file (displayBitsOf). nullptr, and the caller writes
  // in-process, when no executable was offered, FRACALEIDO_IMAGE_WRITER_PROCESS is 0, or the
  // process cannot be started. The writer is killed when the thread that started it ends
  // (PR_SET_PDEATHSIG), so start it on the thread that will wait for its answer.
  static std::unique_ptr<ImageWriterProcess> start(size_t pixels, int bits);

  // Closes the socket: a writer that got no request exits. Reaps it without waiting.
  ~ImageWriterProcess();
  ImageWriterProcess(const ImageWriterProcess&) = delete;
  ImageWriterProcess& operator=(const ImageWriterProcess&) = delete;

  // writeImage's contract for a PNG, TIFF or JPEG path: the display codes here, the file there;
  // what the writer threw is thrown again here, of the same kind and with the same message.
  // One image per writer (a second call is an InternalError). false, with nothing thrown, when
  // the writer ended without answering (killed, crashed): the temporary file it may have left
  // is removed, endedWithoutAnswer() says how it ended, and the caller writes the frame itself.
  bool writeImage(const std::filesystem::path& path, const FrameBuffers& frame, const ImageWriteSettings& settings);

  // "killed by signal 9", "exit status 1" after writeImage returned false; empty otherwise.
  const std::string& endedWithoutAnswer() const { return endedWithoutAnswer_; }

  // The writer's peak resident memory (KiB) as it answered writeImage; 0 before.
  // A job's memory is this process's and the writer's together (tools/bench/run adds them).
  int64_t peakRssKiB() const { return peakRssKiB_; }

 private:
  ImageWriterProcess(pid_t pid, int socket, std::filesystem::file_time_type started)
      : pid_(pid), socket_(socket), started_(started) {}

  pid_t pid_;
  int socket_;
  std::filesystem::file_time_type started_;  // for the temporary files a dead writer leaves
  bool asked_ = false;
  bool reaped_ = false;
  std::string endedWithoutAnswer_;
  int64_t peakRssKiB_ = 0;
};

}  // namespace fracaleido::output
