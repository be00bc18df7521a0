// The seed's distance estimator and orbit trap, the classic traps, with the operator stack
// injected. Needs the uniform block `u` (FrameUniforms) declared before this file is included.
// CPU twin: engine/fractal/distance_estimator.cpp.
//
// The loops here test at the bottom (do-while; their counts are at least 1, render's
// checkCounts): lavapipe's compiler (gallivm) leaves a loop only at the end of a turn, once no
// lane is left, so a loop that tests at the top runs its body once more, every lane masked
// off, after the last lane has left: an iteration of the operator stack more per evaluation.
// (The march's and the cone's step loops keep their test on top: tested at the bottom the
// march was slower; docs/shading.md has the figures.)

//@inject OPERATOR_FUNCTIONS

// Iteration i of the distance estimator: the operators in order (those with an iteration range
// only in its iterations), then p = p*scale + offset and dr = dr*|scale| + 1. The only place
// the operator stack is applied in the estimator: every DE below, in one chain or in several,
// is a loop of this step (the driver inlines it).
void distanceEstimateStep(inout vec3 p, inout float dr, vec3 offset, float scale, float absScale, int i) {
  //@inject OPERATOR_CALLS
  p = p * scale + offset;
  dr = dr * absScale + 1.0;
}

// p0 = p; dr = 1; per iteration: distanceEstimateStep; DE = length(p) / |dr|. Along the way,
// the classic traps: the smallest distance of the iterates (after each whole iteration) to the
// origin (x), the plane (y) and the point (z) (fractal::DistanceEstimator::trapDistances).
// Callers that ignore `trap` pay nothing for it: the driver inlines the function and drops the
// unused minima.
float distanceEstimateTrapped(vec3 p, out vec3 trap) {
  vec3 offset = u.flags.x != 0 ? p : u.fractal.xyz;  // `offset: position` uses p0
  float scale = u.fractal.w;
  float absScale = abs(scale);
  float dr = 1.0;
  trap = vec3(uintBitsToFloat(0x7f800000u));
  int i = 0;
  do {
    distanceEstimateStep(p, dr, offset, scale, absScale, i);
    trap = min(trap, vec3(length(p), abs(dot(p, u.trapPlane.xyz) - u.trapPlane.w), length(p - u.trapPoint.xyz)));
  } while (++i < u.sizes.w);
  return length(p) / abs(dr);
}

// Pass i of the original shader's orbit trap: the operator stack without the scale/offset
// step (dr unused); an operator with an iteration range in the passes of its range.
void orbitTrapStep(inout vec3 p, inout float dr, int i) {
  //@inject OPERATOR_CALLS
}

float distanceEstimate(vec3 p) {
  vec3 unusedTrap;
  return distanceEstimateTrapped(p, unusedTrap);
}

// The original shader's orbit trap: spherical coordinates of |hit * 0.8| put through the
// operator stack 8 times (no scale/offset step), weights = normalize(|p|).
vec3 orbitTrapStart(vec3 hit) {
  vec3 q = abs(hit * 0.8);
  float r = length(q);
  q /= r;  // r = 0 (the origin has no direction) is caught by orbitTrapWeightsOf
  // theta = acos(q.z), written with atan: lavapipe's acos is only good to ~1.6e-4.
  float theta = atan(length(q.xy), q.z);
  float phi = atan(q.y, q.x);
  if (phi < 0.0) phi += 6.28318530718;
  return vec3(phi, theta, r);
}

vec3 orbitTrapWeightsOf(vec3 hit, vec3 p) {
  if (length(abs(hit * 0.8)) == 0.0) return vec3(0.57735027);  // equal weights
  vec3 w = abs(p);
  float len = length(w);
  return len > 0.0 ? w / len : vec3(0.57735027);
}

vec3 orbitTrapWeights(vec3 hit) {
  vec3 p = orbitTrapStart(hit);
  float dr = 1.0;
  int i = 0;
  do {
    orbitTrapStep(p, dr, i);
  } while (++i < 8);
  return orbitTrapWeightsOf(hit, p);
}

// The estimator and the orbit trap in 2, 4 and 8 independent dependency chains, generated
// (shader::distanceChains): distanceEstimatePair / Quad / Oct and orbitTrapWeightsPair / Quad,
// each point computed exactly as the one-chain function computes it, in one loop. On a CPU
// device fewer chains leave the core waiting on results (docs/shading.md); points in an
// array, looped over, were kept in memory by lavapipe, hence a chain written out per point.
//@inject DISTANCE_CHAINS

// The gradient of central differences g with step h: xyz the unit normal, as the CPU
// reference's normal(); w the gradient's length, fractal::gradientLength (DE-based AO needs it).
vec4 gradientOf(vec3 g, float h) {
  float len = length(g);
  return len > 0.0 ? vec4(g / len, len / (2.0 * h)) : vec4(0.0);
}

// Central differences of the DE with step h (6 evaluations), see gradientOf.
vec4 surfaceGradient(vec3 p, float h) {
  vec3 g = vec3(distanceEstimate(p + vec3(h, 0, 0)) - distanceEstimate(p - vec3(h, 0, 0)),
                distanceEstimate(p + vec3(0, h, 0)) - distanceEstimate(p - vec3(0, h, 0)),
                distanceEstimate(p + vec3(0, 0, h)) - distanceEstimate(p - vec3(0, 0, h)));
  return gradientOf(g, h);
}

// surfaceGradient at two points, each exactly as surfaceGradient computes it, its 6 taps
// evaluated with distanceEstimatePair: march.comp's two rays' normals in one chain of pairs.
void surfaceGradientPair(vec3 pA, float hA, vec3 pB, float hB, out vec4 gradientA, out vec4 gradientB) {
  vec2 xPlus = distanceEstimatePair(pA + vec3(hA, 0, 0), pB + vec3(hB, 0, 0));
  vec2 xMinus = distanceEstimatePair(pA - vec3(hA, 0, 0), pB - vec3(hB, 0, 0));
  vec2 yPlus = distanceEstimatePair(pA + vec3(0, hA, 0), pB + vec3(0, hB, 0));
  vec2 yMinus = distanceEstimatePair(pA - vec3(0, hA, 0), pB - vec3(0, hB, 0));
  vec2 zPlus = distanceEstimatePair(pA + vec3(0, 0, hA), pB + vec3(0, 0, hB));
  vec2 zMinus = distanceEstimatePair(pA - vec3(0, 0, hA), pB - vec3(0, 0, hB));
  gradientA = gradientOf(vec3(xPlus.x - xMinus.x, yPlus.x - yMinus.x, zPlus.x - zMinus.x), hA);
  gradientB = gradientOf(vec3(xPlus.y - xMinus.y, yPlus.y - yMinus.y, zPlus.y - zMinus.y), hB);
}

// surfaceGradientPair with its twelve taps in three fours (distanceEstimateQuad): the same taps,
// the same values, in four dependency chains instead of two, for a CPU device (surface.comp).
void surfaceGradientPairInFours(vec3 pA, float hA, vec3 pB, float hB, out vec4 gradientA, out vec4 gradientB) {
  vec3 xA = vec3(hA, 0, 0), yA = vec3(0, hA, 0), zA = vec3(0, 0, hA);
  vec3 xB = vec3(hB, 0, 0), yB = vec3(0, hB, 0), zB = vec3(0, 0, hB);
  vec4 first = distanceEstimateQuad(pA + xA, pA - xA, pA + yA, pA - yA);
  vec4 second = distanceEstimateQuad(pA + zA, pA - zA, pB + xB, pB - xB);
  vec4 third = distanceEstimateQuad(pB + yB, pB - yB, pB + zB, pB - zB);
  gradientA = gradientOf(vec3(first.x - first.y, first.z - first.w, second.x - second.y), hA);
  gradientB = gradientOf(vec3(second.z - second.w, third.x - third.y, third.z - third.w), hB);
}

// surfaceGradient at four points, each exactly as surfaceGradient computes it: their 24 taps in
// three eights (distanceEstimateOct), for surface.comp's hits in fours on a CPU device.
void surfaceGradientQuadInEights(vec3 pA, float hA, vec3 pB, float hB, vec3 pC, float hC, vec3 pD, float hD,
                                 out vec4 gradientA, out vec4 gradientB, out vec4 gradientC, out vec4 gradientD) {
  vec3 xA = vec3(hA, 0, 0), yA = vec3(0, hA, 0), zA = vec3(0, 0, hA);
  vec3 xB = vec3(hB, 0, 0), yB = vec3(0, hB, 0), zB = vec3(0, 0, hB);
  vec3 xC = vec3(hC, 0, 0), yC = vec3(0, hC, 0), zC = vec3(0, 0, hC);
  vec3 xD = vec3(hD, 0, 0), yD = vec3(0, hD, 0), zD = vec3(0, 0, hD);
  vec4 a1, a2, b1, b2, c1, c2;  // taps 0-3 and 4-7 of each eight
  a1 = distanceEstimateOct(pA + xA, pA - xA, pA + yA, pA - yA, pA + zA, pA - zA, pB + xB, pB - xB, a2);
  b1 = distanceEstimateOct(pB + yB, pB - yB, pB + zB, pB - zB, pC + xC, pC - xC, pC + yC, pC - yC, b2);
  c1 = distanceEstimateOct(pC + zC, pC - zC, pD + xD, pD - xD, pD + yD, pD - yD, pD + zD, pD - zD, c2);
  gradientA = gradientOf(vec3(a1.x - a1.y, a1.z - a1.w, a2.x - a2.y), hA);
  gradientB = gradientOf(vec3(a2.z - a2.w, b1.x - b1.y, b1.z - b1.w), hB);
  gradientC = gradientOf(vec3(b2.x - b2.y, b2.z - b2.w, c1.x - c1.y), hC);
  gradientD = gradientOf(vec3(c1.z - c1.w, c2.x - c2.y, c2.z - c2.w), hD);
}
