#pragma once
// Where a pixel's anti-aliasing samples look: a fixed, stratified pattern, so a frame is the
// same on every run and neighbouring frames of an animation do not shimmer.
#include <vector>

#include <glm/vec2.hpp>

namespace fracaleido::render {

// `count` >= 1 positions inside the unit pixel, in [0, 1)^2, in render order. The Hammersley
// set shifted to cell centres: x_i = (i + 1/2) / n, y_i = frac(radicalInverse2(i) + 1/(2n)).
// Every column strip 1/n wide holds one sample, and so does every row strip; for n = 4^k it
// is also one sample per cell of a sqrt(n) x sqrt(n) grid. count = 1 is the pixel centre.
std::vector<glm::vec2> samplePositions(int count);

}  // namespace fracaleido::render
