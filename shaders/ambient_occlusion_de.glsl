// Ambient occlusion from the distance estimator, sampled along the normal.
// CPU twin (and the formula): engine/fractal/ambient_occlusion.h deAmbientOcclusion().
// Needs distance.glsl.

float deAmbientOcclusion(vec3 p, vec3 n, float slope, float radius, int samples, float strength) {
  if (!(radius > 0.0) || !(slope > 0.0) || samples < 1) return 1.0;
  float d0 = distanceEstimate(p);
  float count = float(samples);
  float occlusion = 0.0, weights = 0.0;
  int i = 0;  // tested at the bottom (distance.glsl says why); samples >= 1 here
  do {
    float fraction = (float(i) + 0.5) / count;  // s / R
    float s = radius * fraction;
    float weight = exp2(-5.0 * fraction);
    occlusion += weight * clamp(1.0 - (distanceEstimate(p + n * s) - d0) / (slope * s), 0.0, 1.0);
    weights += weight;
  } while (++i < samples);
  return clamp(1.0 - strength * occlusion / weights, 0.0, 1.0);
}
