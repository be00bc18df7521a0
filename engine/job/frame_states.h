#pragma once
// What the renderer takes for one frame of a timeline: the state at the frame's time and, with a
// shutter, the state at each anti-aliasing sample's own time (motion blur of everything that
// moves: the camera, the operators, the lights, the colours).
#include <vector>

#include "scene/frame_state.h"
#include "timeline/timeline.h"

namespace fracaleido::job {

struct FrameStates {
  scene::FrameState frame;
  // Empty where render.shutter is 0 at the frame's time; else one per sample: sample k at
  // t + shutter (u_k - 1/2) / fps (u_k: render::shutterPositions), each with the frame's sample count.
  std::vector<scene::FrameState> atSamples;
};

// Throws what timeline::evaluate throws, at whichever time it throws.
FrameStates evaluateFrame(const timeline::Timeline& timeline, double timeSeconds);

}  // namespace fracaleido::job
