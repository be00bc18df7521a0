#pragma once
// The seed's distance estimator and ray march on the CPU: the oracle the GPU is tested
// against, and the tool `validate` uses to look along camera paths.
#include <limits>
#include <vector>

#include <glm/mat3x3.hpp>
#include <glm/vec3.hpp>

#include "fractal/operator.h"
#include "fractal/orbit_traps.h"

namespace fracaleido::fractal {

struct FractalParams {
  int iterations = 25;
  float scale = 2.0f;
  bool offsetIsPosition = false;  // the original's Julia/Mandelbrot switch: offset = the point p0
  glm::vec3 offset{-1, -1, -1};
  std::vector<Operator> operators;
};

class DistanceEstimator {
 public:
  explicit DistanceEstimator(FractalParams params);

  // p0 = p; dr = 1; per iteration: the operators in order, then p = p*scale + offset,
  // dr = dr*|scale| + 1; DE = length(p) / |dr|.
  float operator()(glm::vec3 p) const;

  // Central differences of the DE with step h (6 evaluations), normalised.
  glm::vec3 normal(glm::vec3 p, float h) const;

  // The original shader's orbit-trap weights w at a hit point (unit length, components >= 0):
  // q = |hit*0.8| in spherical coordinates (phi, theta, r), the operator stack applied 8 times
  // without the scale/offset step, w = normalize(|p|). Albedo = w.x*c1 + w.y*c2 + w.z*c3.
  glm::vec3 orbitTrapWeights(glm::vec3 hit) const;

  // The classic orbit traps of p's orbit (fractal/orbit_traps.h): the DE loop, keeping the
  // smallest distance from each iterate to the origin, the plane and the point of `shapes`.
  TrapDistances trapDistances(glm::vec3 p, const TrapShapes& shapes) const;

  const FractalParams& params() const { return params_; }

 private:
  void applyOperators(glm::vec3& p, float& dr, int iteration) const;  // those whose range holds `iteration`

  FractalParams params_;
  std::vector<PackedOperator> packed_;  // one per operator: what its GLSL twin reads, packed once
};

// The recommended `render.over_relaxation` omega: of 1.2, 1.4 and 1.6 on the shipped timelines,
// 1.2 saves the most DE evaluations with the image kept (docs/shading.md, Performance); larger
// omegas fail the overlap test early and march plainly from there on.
inline constexpr float kOverRelaxation = 1.2f;

struct MarchSettings {
  int maxSteps = 200;
  float maxDistance = 29.0f;
  float coneFactor = 0.001f;    // pixel_angle / detail: a hit is dist < t * coneFactor
  float overRelaxation = 1.0f;  // omega; 1 = the seed's plain steps
  float boundingRadius = 0.0f;  // boundingRadius(): rays march only inside it; 0 = no sphere
};

struct MarchResult {
  bool hit = false;
  float t = 0;                                             // ray parameter at the hit (or where the march stopped)
  int steps = 0;                                           // DE evaluations taken by the march
  float closest = std::numeric_limits<float>::infinity();  // the smallest DE evaluated (glow)
};

// The radius of a sphere about the origin outside which no point is a hit: DE(p) >= threshold
// wherever |p| >= the radius, for any hit threshold up to `maxThreshold` (max_distance times
// the cone factor); 0 where no bound is known (|scale| <= 1, `offset: position`, or an operator
// without a NormBound). Why it holds: each operator promises |op(p)| >= |p| - shrink with dr
// unchanged wherever |p| >= its radius (NormBound: plane folds and rotations keep |p|, a box
// fold shrinks it by at most 2 limit sqrt(3), a sphere fold is the identity outside
// sqrt(fixed_radius2)). With B the shrinks added up, outside max(radius) + B every operator
// keeps its promise, and outside R0 = (|s| B + |offset|) / (|s| - 1) the orbit grows,
// |p_n| - R0 >= |s|^n (|p| - R0), while dr_n <= |s|^(n+1) / (|s| - 1): DE >= (|p| - R0) (|s| - 1) / |s|.
float boundingRadius(const FractalParams& params, float maxThreshold);

// [t0, t1] of the ray inside the sphere of `radius` about the origin (t0 = 0 from inside);
// false if it misses or lies behind. march and softShadow march only that stretch.
bool insideBound(glm::vec3 origin, glm::vec3 direction, float radius, float& t0, float& t1);

// Sphere tracing from t = 0 with the seed's stop rules (docs/shading.md); with omega > 1
// over-relaxed (Keinert et al. 2014) with its fallback: when the DE spheres of two samples do
// not overlap by the hit threshold t * coneFactor, back to the plain step from the previous
// one, and plain steps from there on. With a bounding radius, only the ray's stretch inside
// that sphere is marched (from its entry; a ray that misses it takes no steps).
// The GPU twin is shaders/march.comp.
MarchResult march(const DistanceEstimator& de, glm::vec3 origin, glm::vec3 direction, const MarchSettings& s);

// The normal-difference step at a hit: half the hit threshold there, never below 1e-6.
float normalStep(float t, float coneFactor);

}  // namespace fracaleido::fractal
