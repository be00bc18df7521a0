#include "fractal/distance_estimator.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <glm/vec2.hpp>
#include <limits>
#include <optional>

namespace fracaleido::fractal {

DistanceEstimator::DistanceEstimator(FractalParams params) : params_(std::move(params)) {
  packed_.reserve(params_.operators.size());
  for (const Operator& op : params_.operators) packed_.push_back(pack(op));
}

void DistanceEstimator::applyOperators(glm::vec3& p, float& dr, int iteration) const {
  for (size_t k = 0; k < params_.operators.size(); ++k) {
    const Operator& op = params_.operators[k];
    if (op.iterations.contains(iteration)) op.descriptor->apply(packed_[k], p, dr);
  }
}

float DistanceEstimator::operator()(glm::vec3 p) const {
  const glm::vec3 p0 = p;
  const glm::vec3 offset = params_.offsetIsPosition ? p0 : params_.offset;
  const float absScale = std::abs(params_.scale);
  float dr = 1.0f;
  for (int i = 0; i < params_.iterations; ++i) {
    applyOperators(p, dr, i);
    p = p * params_.scale + offset;
    dr = dr * absScale + 1.0f;
  }
  return glm::length(p) / std::abs(dr);
}

TrapDistances DistanceEstimator::trapDistances(glm::vec3 p, const TrapShapes& shapes) const {
  const glm::vec3 offset = params_.offsetIsPosition ? p : params_.offset;
  const float absScale = std::abs(params_.scale);
  const float inf = std::numeric_limits<float>::infinity();
  TrapDistances trap{inf, inf, inf};
  float dr = 1.0f;
  for (int i = 0; i < params_.iterations; ++i) {
    applyOperators(p, dr, i);
    p = p * params_.scale + offset;
    dr = dr * absScale + 1.0f;
    trap.origin = std::min(trap.origin, glm::length(p));
    trap.plane = std::min(trap.plane, std::abs(glm::dot(p, shapes.planeNormal) - shapes.planeDistance));
    trap.point = std::min(trap.point, glm::length(p - shapes.point));
  }
  return trap;
}

glm::vec3 DistanceEstimator::normal(glm::vec3 p, float h) const {
  const DistanceEstimator& de = *this;
  const glm::vec3 g{de(p + glm::vec3(h, 0, 0)) - de(p - glm::vec3(h, 0, 0)),
                    de(p + glm::vec3(0, h, 0)) - de(p - glm::vec3(0, h, 0)),
                    de(p + glm::vec3(0, 0, h)) - de(p - glm::vec3(0, 0, h))};
  const float len = glm::length(g);
  return len > 0.0f ? g / len : glm::vec3(0.0f);
}

glm::vec3 DistanceEstimator::orbitTrapWeights(glm::vec3 hit) const {
  const glm::vec3 equal(0.57735027f);  // the origin has no direction: equal weights
  glm::vec3 q = glm::abs(hit * 0.8f);
  const float r = glm::length(q);
  if (r == 0.0f) return equal;
  q /= r;
  // theta = acos(q.z), in the atan form the GPU uses (better conditioned near the poles).
  const float theta = std::atan2(glm::length(glm::vec2(q.x, q.y)), q.z);
  float phi = std::atan2(q.y, q.x);
  if (phi < 0.0f) phi += 6.28318530718f;
  glm::vec3 p(phi, theta, r);
  float dr = 1.0f;
  for (int i = 0; i < 8; ++i) applyOperators(p, dr, i);
  const glm::vec3 w = glm::abs(p);
  const float len = glm::length(w);
  return len > 0.0f ? w / len : equal;
}

float boundingRadius(const FractalParams& params, float maxThreshold) {
  const float s = std::abs(params.scale);
  if (!(s > 1.0f) || params.offsetIsPosition) return 0.0f;
  // Every operator's shrink, as if each applied in every iteration: an operator that skips an
  // iteration (its `iterations` range) keeps |p| there, which shrinks it less.
  float shrink = 0.0f, foldRadius = 0.0f;
  for (const Operator& op : params.operators) {
    const std::optional<NormBound> bound = op.descriptor->bound(op.values);
    if (!bound) return 0.0f;
    shrink += bound->shrink;
    foldRadius = std::max(foldRadius, bound->radius);
  }
  const float r0 = (s * shrink + glm::length(params.offset)) / (s - 1.0f);
  const float radius = std::max(r0 + maxThreshold * s / (s - 1.0f), foldRadius + shrink);
  return radius * 1.01f + 1e-3f;  // a margin for float rounding in the orbit
}

bool insideBound(glm::vec3 origin, glm::vec3 direction, float radius, float& t0, float& t1) {
  const float b = glm::dot(origin, direction);
  const float disc = b * b - (glm::dot(origin, origin) - radius * radius);
  if (disc < 0.0f) return false;
  const float root = std::sqrt(disc);
  t0 = std::max(0.0f, -b - root);
  t1 = -b + root;
  return t1 >= 0.0f;
}

MarchResult march(const DistanceEstimator& de, glm::vec3 origin, glm::vec3 direction, const MarchSettings& s) {
  MarchResult result;
  float omega = s.overRelaxation;
  float t = 0.0f, previous = 0.0f, stepLength = 0.0f, end = s.maxDistance;
  if (s.boundingRadius > 0.0f) {
    float exit = 0.0f;
    if (!insideBound(origin, direction, s.boundingRadius, t, exit)) return result;
    end = std::min(end, exit);
  }
  for (int step = 0; step < s.maxSteps; ++step) {
    const float dist = de(origin + t * direction);
    result.steps = step + 1;
    result.closest = std::min(result.closest, dist);
    if (omega > 1.0f && dist + previous < stepLength + t * s.coneFactor) {  // a gap: step back
      t += previous - stepLength;
      stepLength = previous;
      omega = 1.0f;
      continue;
    }
    if (dist < t * s.coneFactor) {
      result.hit = true;
      result.t = t;
      return result;
    }
    if (t + dist > end) {
      t += dist;
      break;
    }
    previous = dist;
    stepLength = omega * dist;
    t += stepLength;
  }
  result.t = t;
  return result;
}

float normalStep(float t, float coneFactor) { return std::max(0.5f * t * coneFactor, 1e-6f); }

}  // namespace fracaleido::fractal
