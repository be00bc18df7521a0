#pragma once
// Faults a CPU device's fresh memory in ahead of the shaders, on a thread of its own.
//
// On lavapipe, device memory is host memory that Mesa took from malloc, and nothing has
// touched it yet when it is bound. The first write to each page then costs a page fault, and
// on a virtual machine also the host's backing of the page: 250-350 MB/s measured here,
// against 10 GB/s for memory already touched. A 1280x720 PNG frame's images are 74 MB, some
// 0.2 s of the render's CPU time. MADV_POPULATE_WRITE (Linux 5.14) does those faults without
// writing anything, and on this thread it runs while the main thread is still creating
// pipelines, with a core to spare. The contents are never changed, so a range that the
// shaders reach first, or that is freed meanwhile, is only a wasted call.
#include <condition_variable>
#include <cstddef>
#include <deque>
#include <mutex>
#include <thread>
#include <utility>

namespace fracaleido::gpu {

class Prefaulter {
 public:
  Prefaulter() = default;
  // Drops what is still queued and waits for the range in progress.
  ~Prefaulter();
  Prefaulter(const Prefaulter&) = delete;
  Prefaulter& operator=(const Prefaulter&) = delete;

  // Queues [start, start + bytes) (whole pages inside it); starts the thread on first use.
  void populate(void* start, size_t bytes);
  // Blocks until every queued range is done (tests and benchmarks).
  void wait();
  // Bytes whose population the kernel accepted; 0 where it has no MADV_POPULATE_WRITE.
  size_t populatedBytes();

 private:
  void run();

  std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<std::pair<void*, size_t>> queue_;
  bool busy_ = false;
  bool stopping_ = false;
  size_t populated_ = 0;
  std::thread thread_;
};

}  // namespace fracaleido::gpu
