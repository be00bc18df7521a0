#pragma once
// Device time of the frame's passes, from GPU timestamps (internal to engine/render). Inside
// a submission: start(), then lap() after each pass's commands; once Context::submit has
// returned, collect() adds each lap to its pass. On a device without timestamps it records
// nothing and the times stay 0.
#include <optional>
#include <vector>

#include "gpu/context.h"
#include "render/frame_renderer.h"

namespace fracaleido::render {

class PassClock {
 public:
  using Pass = double GpuPassSeconds::*;

  explicit PassClock(gpu::Context& context);

  void start(gpu::Commands& commands);
  void lap(gpu::Commands& commands, Pass pass);
  void collect(GpuPassSeconds& totals);

 private:
  std::optional<gpu::TimestampPool> pool_;
  std::vector<Pass> laps_;  // of the submission being recorded
};

}  // namespace fracaleido::render
