#include "gpu/prefault.h"

#include <sys/mman.h>

#include <cstdint>

#ifndef MADV_POPULATE_WRITE
#define MADV_POPULATE_WRITE 23  // Linux 5.14's value, for C libraries that predate it
#endif

namespace fracaleido::gpu {

Prefaulter::~Prefaulter() {
  {
    std::lock_guard lock(mutex_);
    stopping_ = true;
    queue_.clear();
  }
  changed_.notify_all();
  if (thread_.joinable()) thread_.join();
}

void Prefaulter::populate(void* start, size_t bytes) {
  constexpr uintptr_t kPage = 4096;
  const auto first = (reinterpret_cast<uintptr_t>(start) + kPage - 1) & ~(kPage - 1);
  const auto end = (reinterpret_cast<uintptr_t>(start) + bytes) & ~(kPage - 1);
  if (end <= first) return;
  {
    std::lock_guard lock(mutex_);
    queue_.emplace_back(reinterpret_cast<void*>(first), end - first);
    if (!thread_.joinable()) thread_ = std::thread([this] { run(); });
  }
  changed_.notify_all();
}

void Prefaulter::wait() {
  std::unique_lock lock(mutex_);
  changed_.wait(lock, [this] { return queue_.empty() && !busy_; });
}

size_t Prefaulter::populatedBytes() {
  std::lock_guard lock(mutex_);
  return populated_;
}

void Prefaulter::run() {
  std::unique_lock lock(mutex_);
  for (;;) {
    changed_.wait(lock, [this] { return stopping_ || !queue_.empty(); });
    if (stopping_) return;
    const auto [start, bytes] = queue_.front();
    queue_.pop_front();
    busy_ = true;
    lock.unlock();
    // Fails with EINVAL on kernels before 5.14: the shaders then fault the pages themselves.
    const bool done = madvise(start, bytes, MADV_POPULATE_WRITE) == 0;
    lock.lock();
    busy_ = false;
    if (done) populated_ += bytes;
    changed_.notify_all();
  }
}

}  // namespace fracaleido::gpu
