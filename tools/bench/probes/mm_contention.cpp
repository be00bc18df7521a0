// fracaleido-mm-probe: what address-space work costs when other threads of the same process
// run beside it, against the same work in another process. Prints one line per case.
//
// Why it exists (docs/performance.md "Where a still's CPU goes"): on the VMs this
// project is measured on, every mmap, first touch, mprotect and munmap of a process with a
// second running thread pays for TLB shootdowns between its CPUs, which the hypervisor makes
// dear. Loading OpenImageIO's ~260 libraries is that kind of work, and so is the driver's
// loading; this probe shows in isolation why loading them on a thread beside the frame cost
// more than the same loading in another process (the measurement behind the media plug-in's
// writer process, since removed: docs/performance.md says why).
//
// Each "round" maps 64 KiB, touches two pages, write-protects one, and unmaps it.
#include <pthread.h>
#include <sys/mman.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <thread>

namespace {

using Clock = std::chrono::steady_clock;
constexpr int kRounds = 20000;
constexpr size_t kMapBytes = 64 * 1024;

void addressSpaceWork() {
  for (int i = 0; i < kRounds; ++i) {
    void* mapped = mmap(nullptr, kMapBytes, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
    if (mapped == MAP_FAILED) {
      std::perror("mmap");
      std::exit(1);
    }
    auto* bytes = static_cast<volatile char*>(mapped);
    bytes[0] = 1;
    bytes[40000] = 1;
    mprotect(mapped, 4096, PROT_READ);
    munmap(mapped, kMapBytes);
  }
}

// Arithmetic only, no memory management: a sibling that merely runs.
void spinUntil(const std::atomic<bool>& stop) {
  volatile double x = 0;
  while (!stop.load(std::memory_order_relaxed)) x = x + 1;
}

double millisecondsOf(void (*body)()) {
  const auto start = Clock::now();
  body();
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

void alone() { addressSpaceWork(); }

void besideSpinningThread() {
  std::atomic<bool> stop{false};
  std::thread sibling([&] { spinUntil(stop); });
  addressSpaceWork();
  stop = true;
  sibling.join();
}

void twoThreads() {
  std::thread sibling(addressSpaceWork);
  addressSpaceWork();
  sibling.join();
}

void twoProcesses() {
  const pid_t child = fork();
  if (child < 0) {
    std::perror("fork");
    std::exit(1);
  }
  if (child == 0) {
    addressSpaceWork();
    _exit(0);
  }
  addressSpaceWork();
  waitpid(child, nullptr, 0);
}

}  // namespace

int main() {
  std::printf("fracaleido-mm-probe: %d rounds of mmap + 2 touches + mprotect + munmap each, wall ms\n", kRounds);
  const double one = millisecondsOf(alone);
  std::printf("| case | ms | vs. alone |\n|---|---|---|\n");
  std::printf("| one thread alone | %.0f | 1.00 |\n", one);
  const double spinning = millisecondsOf(besideSpinningThread);
  std::printf("| one thread, a sibling thread computing | %.0f | %.2f |\n", spinning, spinning / one);
  const double threads = millisecondsOf(twoThreads);
  std::printf("| two threads, both doing it (twice the work) | %.0f | %.2f |\n", threads, threads / one);
  const double processes = millisecondsOf(twoProcesses);
  std::printf("| two processes, both doing it (twice the work) | %.0f | %.2f |\n", processes, processes / one);
  return 0;
}
