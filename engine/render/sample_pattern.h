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

// When sample i of `count` happens, as a fraction of the shutter interval in (0, 1): the
// centres of `count` equal strata, one each, in an order chosen to be unrelated to the samples'
// places in their pixels (of 256 fixed shuffles, the least correlated with samplePositions' x
// and y). count = 1 is the middle, the frame's own time.
std::vector<float> shutterPositions(int count);

// Where sample i of `count` looks through a thin lens: a point of the unit disk. Vogel's
// sunflower spiral (point k at radius sqrt((k + 1/2) / count), the golden angle from the one
// before: as many points in every ring of equal area, evenly round), in an order chosen as
// shutterPositions' is, unrelated to the pixel's places and to the times. count = 1 is the
// lens's centre: the pinhole.
std::vector<glm::vec2> lensPositions(int count);

}  // namespace fracaleido::render
