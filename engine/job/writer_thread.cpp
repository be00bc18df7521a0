#include "job/writer_thread.h"

#include <chrono>

namespace fracaleido::job {

WriterThread::WriterThread(FrameSink& sink, size_t capacity, Written written)
    : sink_(sink),
      capacity_(capacity),
      written_(std::move(written)),
      thread_(capacity > 0 ? std::thread([this] { run(); }) : std::thread()) {}

WriterThread::~WriterThread() { stop(); }

void WriterThread::stop() {
  {
    std::lock_guard lock(mutex_);
    closing_ = true;
  }
  hasWork_.notify_one();
  if (thread_.joinable()) thread_.join();
}

void WriterThread::consume(const FrameInfo& info, FrameBuffers&& buffers) {
  if (capacity_ == 0) {
    if (error_) std::rethrow_exception(error_);
    std::pair<FrameInfo, FrameBuffers> item(info, std::move(buffers));
    write(item);
    if (error_) std::rethrow_exception(error_);
    return;
  }
  const auto start = std::chrono::steady_clock::now();
  std::unique_lock lock(mutex_);
  hasRoom_.wait(lock, [this] { return waiting_.size() < capacity_ || error_; });
  blockedSeconds_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (error_) std::rethrow_exception(error_);
  waiting_.emplace_back(info, std::move(buffers));
  lock.unlock();
  hasWork_.notify_one();
}

void WriterThread::finish() {
  stop();
  if (error_) std::rethrow_exception(error_);
  sink_.finish();
}

void WriterThread::write(std::pair<FrameInfo, FrameBuffers>& item) {
  using Clock = std::chrono::steady_clock;
  try {
    const Clock::time_point start = Clock::now();
    sink_.consume(item.first, std::move(item.second));
    if (written_) written_(item.first, std::chrono::duration<double>(Clock::now() - start).count());
  } catch (...) {
    std::lock_guard errorLock(mutex_);
    error_ = std::current_exception();
    hasRoom_.notify_all();
  }
}

void WriterThread::run() {
  while (true) {
    std::unique_lock lock(mutex_);
    hasWork_.wait(lock, [this] { return !waiting_.empty() || closing_; });
    if (waiting_.empty()) return;  // closing, and everything is written
    std::pair<FrameInfo, FrameBuffers> item = std::move(waiting_.front());
    waiting_.pop_front();
    const bool failed = error_ != nullptr;
    lock.unlock();
    hasRoom_.notify_one();
    if (failed) continue;  // drop frames after an error: the job is ending
    write(item);
  }
}

}  // namespace fracaleido::job
