#include "de_count.h"

namespace fracaleido::bench {

DeCount countDeEvaluations(const FrameBuffers& frame, const scene::FrameState& state) {
  const double samples = state.march.samples;
  double steps = 0, hits = 0;
  for (size_t i = 0; i < frame.pixelCount(); ++i) {
    steps += frame.aovs[aov::kSteps][i];
    hits += frame.rgba[4 * i + 3];  // coverage: the share of the pixel's samples that hit
  }
  DeCount count;
  count.march = steps * samples;
  count.hitSamples = hits * samples;
  count.normal = kNormalTaps * count.hitSamples;
  const scene::ColoringMode mode = state.coloring.mode;
  const bool classicTrap = mode == scene::ColoringMode::OriginTrap || mode == scene::ColoringMode::PlaneTrap ||
                           mode == scene::ColoringMode::PointTrap;
  if (classicTrap) count.trap = count.hitSamples;
  if (state.ao.enabled && state.ao.mode == scene::AoMode::De) count.deAo = state.ao.steps * count.hitSamples;
  return count;
}

}  // namespace fracaleido::bench
