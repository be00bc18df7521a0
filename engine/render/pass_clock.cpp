#include "render/pass_clock.h"

#include "core/errors.h"

namespace fracaleido::render {
namespace {
// The most laps one submission records: HBAO, two blur axes, shade, and some to spare.
constexpr uint32_t kSlots = 8;
}  // namespace

PassClock::PassClock(gpu::Context& context) {
  if (context.supportsTimestamps()) pool_ = context.createTimestampPool(kSlots);
}

void PassClock::start(gpu::Commands& commands) {
  laps_.clear();
  if (!pool_) return;
  commands.resetTimestamps(*pool_);
  commands.writeTimestamp(*pool_, 0);
}

void PassClock::lap(gpu::Commands& commands, Pass pass) {
  if (!pool_) return;
  if (laps_.size() + 1 >= kSlots) throw InternalError("PassClock: more than 7 laps in one submission");
  laps_.push_back(pass);
  commands.writeTimestamp(*pool_, static_cast<uint32_t>(laps_.size()));
}

void PassClock::collect(GpuPassSeconds& totals) {
  if (!pool_ || laps_.empty()) return;
  const std::vector<double> ns = pool_->readNanoseconds(0, static_cast<uint32_t>(laps_.size()) + 1);
  for (size_t i = 0; i < laps_.size(); ++i) totals.*laps_[i] += (ns[i + 1] - ns[i]) * 1e-9;
  laps_.clear();
}

}  // namespace fracaleido::render
