#include "job/stop_signals.h"

#include <atomic>
#include <csignal>
#include <cstdlib>

namespace fracaleido::job {
namespace {

std::atomic<int> gReceived{0};  // async-signal-safe: lock-free atomic int
struct sigaction gPreviousTerm, gPreviousInt;

extern "C" void onStopSignal(int signal) { gReceived.store(signal); }

}  // namespace

StopSignals::StopSignals() {
  gReceived.store(0);
  struct sigaction action {};
  action.sa_handler = onStopSignal;
  sigemptyset(&action.sa_mask);
  sigaction(SIGTERM, &action, &gPreviousTerm);
  sigaction(SIGINT, &action, &gPreviousInt);
}

StopSignals::~StopSignals() {
  sigaction(SIGTERM, &gPreviousTerm, nullptr);
  sigaction(SIGINT, &gPreviousInt, nullptr);
}

int StopSignals::received() { return gReceived.load(); }

void dieBy(int signal) {
  std::signal(signal, SIG_DFL);
  std::raise(signal);
  std::_Exit(128 + signal);  // not reached: the default action of SIGTERM/SIGINT ends the process
}

}  // namespace fracaleido::job
