#pragma once
// What the harness's throughput kernels (fma_peak.h, de_ceiling.h) share: one dispatch timed by
// GPU timestamps, and its work grown until the timing is long enough to trust.
#include <functional>
#include <string>

#include "gpu/context.h"

namespace fracaleido::bench {

// Device seconds of one submission of `dispatch` (recorded between two timestamps).
double timedDispatchSeconds(gpu::Context& context, gpu::TimestampPool& pool, const std::string& what,
                            const std::function<void(gpu::Commands&)>& dispatch);

struct GrownTiming {
  int count = 0;       // the work count the timing was taken at
  double seconds = 0;  // the fastest of the rounds at that count
};

// `secondsFor(count)` once untimed (lavapipe compiles at the first dispatch), then with `count`
// grown from `first` (at most `most`) until it takes >= minSeconds, then the fastest of `rounds`.
GrownTiming growUntilLongEnough(const std::function<double(int)>& secondsFor, int first, int most, double minSeconds,
                                int rounds);

}  // namespace fracaleido::bench
