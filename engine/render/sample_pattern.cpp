#include "render/sample_pattern.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <mutex>
#include <numbers>
#include <numeric>

#include "core/errors.h"

namespace fracaleido::render {
namespace {

// Van der Corput: the bits of i mirrored about the binary point (1 -> 0.5, 2 -> 0.25, 3 -> 0.75).
float radicalInverse2(uint32_t i) {
  uint32_t bits = i;
  bits = (bits << 16u) | (bits >> 16u);
  bits = ((bits & 0x55555555u) << 1u) | ((bits & 0xAAAAAAAAu) >> 1u);
  bits = ((bits & 0x33333333u) << 2u) | ((bits & 0xCCCCCCCCu) >> 2u);
  bits = ((bits & 0x0F0F0F0Fu) << 4u) | ((bits & 0xF0F0F0F0u) >> 4u);
  bits = ((bits & 0x00FF00FFu) << 8u) | ((bits & 0xFF00FF00u) >> 8u);
  return static_cast<float>(static_cast<double>(bits) / 4294967296.0);
}

// SplitMix64 (Steele, Lea and Flood): a generator of our own, so that a shuffle is the same on
// every platform and standard library (std::shuffle's algorithm is the library's).
uint64_t splitMix64(uint64_t& state) {
  uint64_t z = (state += 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

double correlation(const std::vector<double>& a, const std::vector<double>& b) {
  const auto n = static_cast<double>(a.size());
  double meanA = 0, meanB = 0;
  for (size_t i = 0; i < a.size(); ++i) meanA += a[i] / n, meanB += b[i] / n;
  double ab = 0, aa = 0, bb = 0;
  for (size_t i = 0; i < a.size(); ++i) {
    ab += (a[i] - meanA) * (b[i] - meanB);
    aa += (a[i] - meanA) * (a[i] - meanA);
    bb += (b[i] - meanB) * (b[i] - meanB);
  }
  return aa > 0 && bb > 0 ? ab / std::sqrt(aa * bb) : 0.0;
}

using Coordinates = std::vector<std::vector<double>>;  // per dimension, the value of each sample

Coordinates pixelCoordinates(int count) {
  Coordinates pixel(2);
  for (const glm::vec2& p : samplePositions(count)) pixel[0].push_back(p.x), pixel[1].push_back(p.y);
  return pixel;
}

// Which of `count` values each sample takes in a new dimension: of kShuffles fixed shuffles
// (Fisher-Yates driven by SplitMix64 from `seed`), the one whose coordinates (`place`: what
// sample i gets from value order[i]) are least correlated with `others`, the samples' coordinates
// in the dimensions they already have. Fixed orders such as a radical inverse's ranks are no
// good here: for fewer samples than the base they are the identity, the pixel's own order.
constexpr int kShuffles = 256;
template <class Place>
std::vector<int> decorrelatedOrder(int count, uint64_t seed, const Coordinates& others, Place place) {
  std::vector<int> best(static_cast<size_t>(count));
  std::iota(best.begin(), best.end(), 0);
  if (count < 3) return best;  // one or two samples: every order is as good
  double bestScore = 2;
  uint64_t state = seed;
  for (int k = 0; k < kShuffles; ++k) {
    std::vector<int> order(static_cast<size_t>(count));
    std::iota(order.begin(), order.end(), 0);
    for (size_t i = order.size() - 1; i > 0; --i) std::swap(order[i], order[splitMix64(state) % (i + 1)]);
    double score = 0;
    for (const std::vector<double>& mine : place(order))
      for (const std::vector<double>& other : others) score = std::max(score, std::abs(correlation(mine, other)));
    if (score < bestScore) bestScore = score, best = order;
  }
  return best;
}

// Vogel's sunflower spiral: point k of n at radius sqrt((k + 1/2) / n), turned by the golden
// angle from the one before. Every ring of equal area holds its share of the points (so the
// second moment is the disk's, 1/2, exactly) and every sector its share to within a point.
glm::vec2 sunflowerPoint(int k, int count) {
  const double radius = std::sqrt((k + 0.5) / count);
  const double angle = k * std::numbers::pi * (3.0 - std::sqrt(5.0));
  return {static_cast<float>(radius * std::cos(angle)), static_cast<float>(radius * std::sin(angle))};
}

std::vector<float> computeShutterPositions(int count) {
  const auto times = [count](const std::vector<int>& order) {
    std::vector<double> t;
    for (const int stratum : order) t.push_back((stratum + 0.5) / count);
    return Coordinates{t};
  };
  const Coordinates chosen = times(decorrelatedOrder(count, 5, pixelCoordinates(count), times));
  std::vector<float> positions;
  for (const double t : chosen[0]) positions.push_back(static_cast<float>(t));
  return positions;
}

std::vector<glm::vec2> computeLensPositions(int count) {
  if (count == 1) return {glm::vec2(0.0f)};
  std::vector<glm::vec2> disk;
  for (int k = 0; k < count; ++k) disk.push_back(sunflowerPoint(k, count));
  const auto points = [&disk](const std::vector<int>& order) {
    Coordinates xy(2);
    for (const int i : order)
      xy[0].push_back(disk[static_cast<size_t>(i)].x), xy[1].push_back(disk[static_cast<size_t>(i)].y);
    return xy;
  };
  Coordinates others = pixelCoordinates(count);
  std::vector<double> times;
  for (const float t : computeShutterPositions(count)) times.push_back(t);
  others.push_back(times);
  std::vector<glm::vec2> positions;
  for (const int i : decorrelatedOrder(count, 3, others, points)) positions.push_back(disk[static_cast<size_t>(i)]);
  return positions;
}

// The patterns of each sample count, made once (choosing among the shuffles is the costly part)
// and shared by the threads that ask: the renderer and the timeline's evaluation of the next frame.
template <class Pattern>
const Pattern& cached(int count, Pattern (*compute)(int)) {
  static std::mutex mutex;
  static std::map<int, Pattern> patterns;
  const std::scoped_lock lock(mutex);
  auto it = patterns.find(count);
  if (it == patterns.end()) it = patterns.emplace(count, compute(count)).first;
  return it->second;
}

}  // namespace

std::vector<float> shutterPositions(int count) { return cached(count, computeShutterPositions); }

std::vector<glm::vec2> lensPositions(int count) { return cached(count, computeLensPositions); }

std::vector<glm::vec2> samplePositions(int count) {
  if (count < 1) throw InternalError("samplePositions: " + std::to_string(count) + " samples");
  const float n = static_cast<float>(count);
  std::vector<glm::vec2> positions;
  for (int i = 0; i < count; ++i) {
    const float y = radicalInverse2(static_cast<uint32_t>(i)) + 0.5f / n;
    positions.emplace_back((static_cast<float>(i) + 0.5f) / n, y - std::floor(y));
  }
  return positions;
}

}  // namespace fracaleido::render
