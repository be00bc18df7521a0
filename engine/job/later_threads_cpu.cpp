#include "job/later_threads_cpu.h"

#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <string>
#include <system_error>

namespace fracaleido::job {
namespace {

double cpuSeconds(clockid_t clock) {
  timespec t{};
  if (::clock_gettime(clock, &t) != 0) return -1;
  return static_cast<double>(t.tv_sec) + static_cast<double>(t.tv_nsec) * 1e-9;
}

// The kernel's CPU clock of thread `tid` of this process: what glibc's pthread_getcpuclockid
// returns (MAKE_THREAD_CPUCLOCK(tid, CPUCLOCK_SCHED) in linux/posix-timers.h), for threads
// that we know only by id. Nanosecond resolution, unlike /proc's 10 ms ticks.
clockid_t threadClock(pid_t tid) {
  constexpr unsigned kPerThreadSched = 2u | 4u;  // CPUCLOCK_SCHED | CPUCLOCK_PERTHREAD_MASK
  return static_cast<clockid_t>((~static_cast<unsigned>(tid) << 3) | kPerThreadSched);
}

std::map<pid_t, double> liveThreads() {
  std::map<pid_t, double> threads;
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator("/proc/self/task", ec)) {
    const auto tid = static_cast<pid_t>(std::strtol(entry.path().filename().c_str(), nullptr, 10));
    const double seconds = cpuSeconds(threadClock(tid));
    if (tid > 0 && seconds >= 0) threads[tid] = seconds;
  }
  return threads;
}

}  // namespace

double thisThreadCpuSeconds() { return cpuSeconds(CLOCK_THREAD_CPUTIME_ID); }

LaterThreadsCpu::LaterThreadsCpu()
    : processStart_(cpuSeconds(CLOCK_PROCESS_CPUTIME_ID)), threadsAtStart_(liveThreads()) {}

double LaterThreadsCpu::seconds() const {
  double earlierThreads = 0;
  for (const auto& [tid, before] : threadsAtStart_) {
    const double now = cpuSeconds(threadClock(tid));
    if (now >= before) earlierThreads += now - before;
  }
  const double later = cpuSeconds(CLOCK_PROCESS_CPUTIME_ID) - processStart_ - earlierThreads;
  return later > 0 ? later : 0;
}

}  // namespace fracaleido::job
