// The writer thread: frames are stored while the caller goes on, in order, with a bounded
// queue, and an error reaches the caller.
#include <chrono>
#include <future>
#include <mutex>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "core/errors.h"
#include "job/writer_thread.h"

namespace fracaleido::job {
namespace {

using namespace std::chrono_literals;

// A sink that holds each frame until the test lets it go, and records what it stored.
class GatedSink : public FrameSink {
 public:
  void consume(const FrameInfo& info, FrameBuffers&& buffers) override {
    std::unique_lock lock(mutex_);
    started_.push_back(info.frame);
    changed_.notify_all();
    changed_.wait(lock, [&] { return released_ > stored_.size(); });
    if (info.frame == failAt_) throw Failure("disk full at frame " + std::to_string(info.frame));
    stored_.push_back(info.frame);
    widths_.push_back(buffers.width);
  }
  void finish() override { finished_ = true; }

  void release(size_t frames) {
    std::lock_guard lock(mutex_);
    released_ += frames;
    changed_.notify_all();
  }
  void waitUntilStarted(size_t count) {
    std::unique_lock lock(mutex_);
    changed_.wait(lock, [&] { return started_.size() >= count; });
  }
  std::vector<int> stored() {
    std::lock_guard lock(mutex_);
    return stored_;
  }

  int failAt_ = -1;
  bool finished_ = false;
  std::vector<int> widths_;

 private:
  std::mutex mutex_;
  std::condition_variable changed_;
  size_t released_ = 0;
  std::vector<int> started_, stored_;
};

FrameBuffers buffersOfWidth(int width) {
  FrameBuffers b;
  b.width = width;
  return b;
}

TEST(WriterThread, TheCallerGoesOnWhileAFrameIsStoredAndTheQueueIsBounded) {
  GatedSink sink;
  std::vector<int> written;
  WriterThread writer(sink, 1, [&](const FrameInfo& info, double) { written.push_back(info.frame); });
  writer.consume({0, 0.0, {}, 0}, buffersOfWidth(10));  // taken by the writer, which is held
  sink.waitUntilStarted(1);
  writer.consume({1, 0.1, {}, 0}, buffersOfWidth(11));  // waits in the queue: still no blocking
  // A third frame has no room until the writer moves on.
  auto third = std::async(std::launch::async, [&] { writer.consume({2, 0.2, {}, 0}, buffersOfWidth(12)); });
  EXPECT_EQ(third.wait_for(100ms), std::future_status::timeout) << "consume() must block when the queue is full";
  EXPECT_TRUE(sink.stored().empty());
  sink.release(1);
  third.get();
  sink.release(2);
  writer.finish();
  EXPECT_EQ(sink.stored(), (std::vector<int>{0, 1, 2})) << "in order";
  EXPECT_EQ(sink.widths_, (std::vector<int>{10, 11, 12})) << "the buffers handed over";
  EXPECT_EQ(written, (std::vector<int>{0, 1, 2}));
  EXPECT_TRUE(sink.finished_);
}

TEST(WriterThread, AWriteErrorReachesTheCallerAndStopsTheWriting) {
  GatedSink sink;
  sink.failAt_ = 1;
  sink.release(100);
  WriterThread writer(sink, 1);
  bool thrown = false;
  try {
    for (int frame = 0; frame < 50; ++frame) writer.consume({frame, 0.0, {}, 0}, buffersOfWidth(frame));
    writer.finish();
  } catch (const Failure& e) {
    thrown = true;
    EXPECT_STREQ(e.what(), "disk full at frame 1");
  }
  EXPECT_TRUE(thrown);
  EXPECT_EQ(sink.stored(), (std::vector<int>{0}));
  EXPECT_FALSE(sink.finished_) << "a failed sequence is not finished";
}

TEST(WriterThread, DestroyingItWritesWhatIsQueued) {
  GatedSink sink;
  sink.release(100);
  {
    WriterThread writer(sink, 1);
    writer.consume({0, 0.0, {}, 0}, buffersOfWidth(1));
    writer.consume({1, 0.0, {}, 0}, buffersOfWidth(1));
  }  // as when rendering fails: the frames already rendered are kept
  EXPECT_EQ(sink.stored(), (std::vector<int>{0, 1}));
}

// Capacity 0 (FRACALEIDO_WRITE_INLINE, for measuring the overlap): consume() stores the frame on
// the caller's thread before it returns, and an error is thrown right there.
TEST(WriterThread, CapacityZeroWritesOnTheCallersThreadBeforeReturning) {
  class ThreadRecorder : public FrameSink {
   public:
    void consume(const FrameInfo& info, FrameBuffers&&) override {
      if (info.frame == 2) throw Failure("disk full at frame 2");
      threads.push_back(std::this_thread::get_id());
    }
    void finish() override { finished = true; }
    std::vector<std::thread::id> threads;
    bool finished = false;
  } sink;
  std::vector<int> written;
  WriterThread writer(sink, 0, [&](const FrameInfo& info, double) { written.push_back(info.frame); });
  writer.consume({0, 0.0, {}, 0}, buffersOfWidth(1));
  EXPECT_EQ(written, std::vector<int>{0}) << "stored before consume() returned";
  writer.consume({1, 0.0, {}, 0}, buffersOfWidth(1));
  EXPECT_EQ(sink.threads, (std::vector<std::thread::id>{std::this_thread::get_id(), std::this_thread::get_id()}));
  EXPECT_THROW(writer.consume({2, 0.0, {}, 0}, buffersOfWidth(1)), Failure);
  EXPECT_THROW(writer.finish(), Failure) << "the first error again";
  EXPECT_FALSE(sink.finished);
}

}  // namespace
}  // namespace fracaleido::job
