#version 450
#extension GL_GOOGLE_cpp_style_line_directive : require
// Surface pass: the rest of the G-buffer at the march's hits (hit_list.glsl says why a pass of
// its own): the unit normal (gNormal, central differences of the DE), the colouring's trap
// values (gTrap) and, in `ao.mode: de`, the AO image. Dispatched indirectly over the hit list
// of one tile, after its march; each invocation takes FRAC_SURFACE_LANE_HITS hits: with
// FRAC_SURFACE_CHAINS 2 (a GPU) two, whose normals and orbit traps go through the paired DE
// (two dependency chains, as the march's rays), with 4 the same two, the normals' twelve taps
// in fours, with 8 (a CPU device) four, their normals' 24 taps in eights and their orbit traps
// in fours. A workgroup takes FRAC_SURFACE_WORKGROUP * FRAC_SURFACE_HITS hits whatever the
// chains (the hit list's workgroup count: hit_list.glsl). The colouring
// (FRAC_SURFACE_COLORING, a FRAC_COLORING_*) and whether the AO is the DE's
// (FRAC_SURFACE_DE_AO) are compiled in, not read from the frame block: lavapipe runs both
// sides of every `if`, uniform ones too, and the arms a frame does not take cost a share of
// the pass (shader::generateSurfaceShader).
// The hit point is the march's (hit.glsl).
//@include "shared/frame_abi.h"
//@inject SURFACE_CHAINS
//@inject SURFACE_MODES
#if FRAC_SURFACE_CHAINS == 8
#define FRAC_SURFACE_LANE_HITS 4
#else
#define FRAC_SURFACE_LANE_HITS 2
#endif
layout(local_size_x = FRAC_SURFACE_WORKGROUP * FRAC_SURFACE_HITS / FRAC_SURFACE_LANE_HITS) in;

//@include "frame_blocks.glsl"
//@inject BINDINGS
layout(push_constant) uniform PassBlock { PassPush push; };

//@include "gbuffer.glsl"
//@include "camera.glsl"
//@include "hit.glsl"
//@include "hit_list.glsl"
//@include "distance.glsl"
//@include "ambient_occlusion_de.glsl"

// What a classic trap's colouring needs from the hit point (gbuffer.glsl, gTrap).
vec3 classicTrapValue(vec3 position) {
  vec3 traps;
  distanceEstimateTrapped(position, traps);
#if FRAC_SURFACE_COLORING == FRAC_COLORING_ORIGIN_TRAP
  return vec3(traps.x, 0.0, 0.0);
#elif FRAC_SURFACE_COLORING == FRAC_COLORING_PLANE_TRAP
  return vec3(traps.y, 0.0, 0.0);
#else
  return vec3(traps.z, 0.0, 0.0);
#endif
}

// What the colouring needs at two hit points; the orbit trap (the default colouring) in pairs,
// as the DE.
void trapValuesPair(vec3 positionA, vec3 positionB, out vec3 trapA, out vec3 trapB) {
#if FRAC_SURFACE_COLORING == FRAC_COLORING_ORBIT_TRAP
  orbitTrapWeightsPair(positionA, positionB, trapA, trapB);
#elif FRAC_SURFACE_COLORING == FRAC_COLORING_SOLID
  trapA = trapB = vec3(0.0);
#else
  trapA = classicTrapValue(positionA);
  trapB = classicTrapValue(positionB);
#endif
}

// The same at four hit points.
void trapValuesQuad(vec3 positionA, vec3 positionB, vec3 positionC, vec3 positionD, out vec3 trapA, out vec3 trapB,
                    out vec3 trapC, out vec3 trapD) {
#if FRAC_SURFACE_COLORING == FRAC_COLORING_ORBIT_TRAP
  orbitTrapWeightsQuad(positionA, positionB, positionC, positionD, trapA, trapB, trapC, trapD);
#else
  trapValuesPair(positionA, positionB, trapA, trapB);
  trapValuesPair(positionC, positionD, trapC, trapD);
#endif
}

// Listed hit `index` of the sample.
Hit listedHit(uint index) {
  ivec2 pixel = unpackPixel(hitList.pixels[index]);
  return hitAt(pixel, imageLoad(gSurface, pixel));
}

// The step of a hit's central differences (fractal::normalStep).
float normalStep(Hit h) { return max(0.5 * h.surface.x * perPixel.march.x, 1e-6); }

void writeHit(Hit h, vec4 gradient, vec3 trap) {
  vec3 n = gradient.xyz;
  imageStore(gNormal, h.pixel, vec4(n, 0.0));
  imageStore(gTrap, h.pixel, vec4(trap, 0.0));
#if FRAC_SURFACE_DE_AO
  float ao = deAmbientOcclusion(h.position, n, gradient.w, perPixel.ao.x, u.aoCounts.y, perPixel.ao.y);
  imageStore(aoImage, h.pixel, vec4(ao, h.surface.y, octEncode(n)));
#endif
}

void main() {
  uint first = hitList.header[FRAC_HIT_LIST_TILE_START] + FRAC_SURFACE_LANE_HITS * gl_GlobalInvocationID.x;
  uint count = hitList.header[FRAC_HIT_LIST_COUNT];
  if (first >= count) return;
  // The last hits of the list: their own twins (the last hit again), not written twice.
  bool hasB = first + 1u < count;
  Hit a = listedHit(first);
  Hit b = listedHit(min(first + 1u, count - 1u));
#if FRAC_SURFACE_LANE_HITS == 4
  bool hasC = first + 2u < count, hasD = first + 3u < count;
  Hit c = listedHit(min(first + 2u, count - 1u));
  Hit d = listedHit(min(first + 3u, count - 1u));
  vec4 gradientA, gradientB, gradientC, gradientD;
  surfaceGradientQuadInEights(a.position, normalStep(a), b.position, normalStep(b), c.position, normalStep(c),
                              d.position, normalStep(d), gradientA, gradientB, gradientC, gradientD);
  vec3 trapA, trapB, trapC, trapD;
  trapValuesQuad(a.position, b.position, c.position, d.position, trapA, trapB, trapC, trapD);
  writeHit(a, gradientA, trapA);
  if (hasB) writeHit(b, gradientB, trapB);
  if (hasC) writeHit(c, gradientC, trapC);
  if (hasD) writeHit(d, gradientD, trapD);
#else
  vec4 gradientA, gradientB;
#if FRAC_SURFACE_CHAINS == 4
  surfaceGradientPairInFours(a.position, normalStep(a), b.position, normalStep(b), gradientA, gradientB);
#else
  surfaceGradientPair(a.position, normalStep(a), b.position, normalStep(b), gradientA, gradientB);
#endif
  vec3 trapA, trapB;
  trapValuesPair(a.position, b.position, trapA, trapB);
  writeHit(a, gradientA, trapA);
  if (hasB) writeHit(b, gradientB, trapB);
#endif
}
