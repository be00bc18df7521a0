#pragma once
// Distance-estimator evaluations of a rendered frame, counted rather than estimated: the
// march's own count comes from the `steps` AOV (shaders/march.comp writes the DE calls of
// each ray there), the per-hit extras from the code of march.comp:
//   march:   sum over pixels and samples of steps       (one DE per step)
//   normal:  kNormalTaps per hit sample                  (surfaceGradient, central differences)
//   trap:    1 per hit sample for origin/plane/point traps (distanceEstimateTrapped)
//   de_ao:   ao.steps per hit sample with `ao.mode: de`  (deAmbientOcclusion)
// The orbit-trap colouring (8 passes of the operators without the scale step) and HBAO
// evaluate no DE. tests/bench check the march part against the CPU reference march and
// kNormalTaps against the generated shader's text.
#include "core/frame_buffers.h"
#include "scene/frame_state.h"

namespace fracaleido::bench {

constexpr int kNormalTaps = 6;

struct DeCount {
  double march = 0;
  double normal = 0;
  double trap = 0;
  double deAo = 0;
  double hitSamples = 0;
  double total() const { return march + normal + trap + deAo; }
};

// `frame` is what FrameRenderer::render(state) returned: steps and coverage are averages over
// state.march.samples samples, so multiplying back by the sample count gives exact totals.
DeCount countDeEvaluations(const FrameBuffers& frame, const scene::FrameState& state);

}  // namespace fracaleido::bench
