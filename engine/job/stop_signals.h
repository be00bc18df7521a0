#pragma once
// SIGTERM / SIGINT during a long job: a farm scheduler's kill (Slurm sends SIGTERM, then
// SIGKILL after KillWait) or the user's Ctrl-C. While a StopSignals object lives, those signals
// only set a flag; the job stops after the frame in flight, lets the writer finish it (or the
// temporary file is removed), and the caller then dies by the same signal (dieBy), so the
// scheduler sees a kill (Slurm CANCELLED, Tractor -15: no automatic retry), not a failure.
namespace fracaleido::job {

class StopSignals {
 public:
  StopSignals();   // installs the handlers
  ~StopSignals();  // restores the previous ones
  StopSignals(const StopSignals&) = delete;
  StopSignals& operator=(const StopSignals&) = delete;

  // The signal received since construction, or 0.
  static int received();
};

// Restores the default action of `signal` and raises it: the process ends as killed by it.
[[noreturn]] void dieBy(int signal);

}  // namespace fracaleido::job
