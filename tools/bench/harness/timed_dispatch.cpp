#include "timed_dispatch.h"

#include <algorithm>
#include <vector>

namespace fracaleido::bench {

double timedDispatchSeconds(gpu::Context& context, gpu::TimestampPool& pool, const std::string& what,
                            const std::function<void(gpu::Commands&)>& dispatch) {
  context.submit(what, [&](gpu::Commands& commands) {
    commands.resetTimestamps(pool);
    commands.writeTimestamp(pool, 0);
    dispatch(commands);
    commands.writeTimestamp(pool, 1);
    commands.hostReadBarrier();
  });
  const std::vector<double> ns = pool.readNanoseconds(0, 2);
  return (ns[1] - ns[0]) * 1e-9;
}

GrownTiming growUntilLongEnough(const std::function<double(int)>& secondsFor, int first, int most, double minSeconds,
                                int rounds) {
  int count = first;
  secondsFor(count);  // lavapipe compiles the shader to machine code at its first dispatch
  for (double seconds = secondsFor(count); seconds < minSeconds && count < most; seconds = secondsFor(count)) {
    const double grow = seconds > 0 ? std::clamp(1.2 * minSeconds / seconds, 2.0, 64.0) : 64.0;
    count = static_cast<int>(std::min(count * grow, static_cast<double>(most)));
  }
  GrownTiming best;
  best.count = count;
  for (int r = 0; r < rounds; ++r) {
    const double seconds = secondsFor(count);
    if (seconds > 0 && (best.seconds == 0 || seconds < best.seconds)) best.seconds = seconds;
  }
  return best;
}

}  // namespace fracaleido::bench
