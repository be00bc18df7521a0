#pragma once
// A FrameSink on a thread of its own, so frame N is written (colour-converted, compressed,
// encoded) while frame N+1 renders: the GPU is kept busy while the CPU converts and encodes the
// previous frame. consume() hands a frame over and returns at once unless
// `capacity` frames already wait, so memory stays bounded: the frame being written, `capacity`
// waiting, and the one rendering. Capacity 0 starts no thread: consume() writes the frame
// before it returns (no overlap; what a benchmark compares the overlap against).
#include <condition_variable>
#include <deque>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <utility>

#include "job/frame_sink.h"

namespace fracaleido::job {

class WriterThread : public FrameSink {
 public:
  // Called on the writer thread after each frame is stored, in frame order.
  using Written = std::function<void(const FrameInfo& info, double writeSeconds)>;

  // `sink` must outlive this object; it is only ever called from the writer thread.
  WriterThread(FrameSink& sink, size_t capacity, Written written = {});
  // Writes what is still waiting, then stops. An error there is dropped: call finish() to hear it.
  ~WriterThread() override;
  WriterThread(const WriterThread&) = delete;
  WriterThread& operator=(const WriterThread&) = delete;

  // Blocks while `capacity` frames wait. Rethrows the first error the writer met (after one,
  // nothing more is written).
  void consume(const FrameInfo& info, FrameBuffers&& buffers) override;
  // Waits until every frame is written, then finishes the sink; rethrows the first error.
  void finish() override;
  // How long consume() has waited for room: the time output held up the caller (rendering).
  double blockedSeconds() const { return blockedSeconds_; }

 private:
  void run();
  void stop();
  // Writes one frame through the sink and reports it; an error is kept in error_.
  void write(std::pair<FrameInfo, FrameBuffers>& item);

  FrameSink& sink_;
  size_t capacity_;  // 0: inline
  Written written_;

  std::mutex mutex_;
  std::condition_variable hasWork_, hasRoom_;
  std::deque<std::pair<FrameInfo, FrameBuffers>> waiting_;
  bool closing_ = false;
  double blockedSeconds_ = 0;  // the caller's thread only
  std::exception_ptr error_;
  std::thread thread_;  // last: starts once everything above exists
};

}  // namespace fracaleido::job
