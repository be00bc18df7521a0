#include "job/frame_states.h"

#include "render/sample_pattern.h"

namespace fracaleido::job {

FrameStates evaluateFrame(const timeline::Timeline& timeline, double timeSeconds) {
  FrameStates states{timeline::evaluate(timeline, timeSeconds), {}};
  const scene::FrameState& frame = states.frame;
  if (frame.march.shutter <= 0) return states;
  for (const float u : render::shutterPositions(frame.march.samples)) {
    scene::FrameState& sample = states.atSamples.emplace_back(
        timeline::evaluate(timeline, timeline::shutterTime(timeline, timeSeconds, frame.march.shutter, u)));
    sample.frame = frame.frame;
    sample.march.samples = frame.march.samples;  // an animated count belongs to the frame, not the sample
  }
  return states;
}

}  // namespace fracaleido::job
