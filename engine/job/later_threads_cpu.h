#pragma once
// How much CPU the output side of a job used (colour conversion, encoding, IO), when it runs
// on threads that libraries start themselves (libx264's frame threads, OpenEXR's pool) as well
// as on ours: the CPU time of every thread that did not exist at a snapshot. The renderer's
// threads (the caller's and the Vulkan driver's, which on lavapipe are the "GPU") all exist
// before the writer starts, so snapshot after the renderer is made and before the sink is.
// Linux only (per-thread CPU clocks of other threads of this process).
#include <sys/types.h>
#include <map>

namespace fracaleido::job {

// CPU seconds the calling thread has used so far.
double thisThreadCpuSeconds();

class LaterThreadsCpu {
 public:
  LaterThreadsCpu();  // the snapshot: the process's CPU time and each live thread's

  // CPU seconds used since the snapshot by threads started after it, finished ones included.
  // A thread of the snapshot that ends meanwhile has its last CPU time counted as theirs.
  double seconds() const;

 private:
  double processStart_ = 0;
  std::map<pid_t, double> threadsAtStart_;  // thread id -> CPU seconds at the snapshot
};

}  // namespace fracaleido::job
