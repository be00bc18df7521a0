#version 450
#extension GL_GOOGLE_cpp_style_line_directive : require
// Shadow pass: for each hit of the tile just marched and each light with shadows, how much of
// the light reaches it (shadow.glsl: 1 lit, 0 occluded, between in the penumbra), into gShadow
// (lights 0-3, one component each) and gShadowMore (lights 4-7); a light without shadows
// leaves its component unwritten and shade.comp does not read it. Dispatched indirectly over
// the hit list after the surface pass, whose normals it reads, with the surface pass's
// workgroup counts (hit_list.glsl): FRAC_SHADOW_RAYS hits an invocation, their rays towards
// each light marched together in that many DE chains (2 on a GPU, 4 on a CPU device:
// render::shadowRaysFor). Built only for frames with a shadowed light.
//@include "shared/frame_abi.h"
//@inject SHADOW_RAYS
layout(local_size_x = FRAC_SURFACE_WORKGROUP * FRAC_SURFACE_HITS / FRAC_SHADOW_RAYS) in;

//@include "frame_blocks.glsl"
//@inject BINDINGS
layout(push_constant) uniform PassBlock { PassPush push; };

//@include "gbuffer.glsl"
//@include "camera.glsl"
//@include "hit.glsl"
//@include "hit_list.glsl"
//@include "distance.glsl"
//@include "shadow.glsl"

Hit listedHit(uint index) {
  ivec2 pixel = unpackPixel(hitList.pixels[index]);
  return hitAt(pixel, imageLoad(gSurface, pixel));
}

// The normal as shade.comp reads it.
vec3 normalAt(Hit h) { return normalize(imageLoad(gNormal, h.pixel).xyz); }

// s into light k's component of a hit's two texels.
void keep(inout vec4 low, inout vec4 high, int k, float s) {
  low = mix(low, vec4(s), equal(ivec4(k), ivec4(0, 1, 2, 3)));
  high = mix(high, vec4(s), equal(ivec4(k), ivec4(4, 5, 6, 7)));
}

void main() {
  uint first = hitList.header[FRAC_HIT_LIST_TILE_START] + FRAC_SHADOW_RAYS * gl_GlobalInvocationID.x;
  uint count = hitList.header[FRAC_HIT_LIST_COUNT];
  if (first >= count) return;
  // The last hits of the list: their own twins (the last hit again), not written twice.
  bool hasB = first + 1u < count;
  Hit a = listedHit(first), b = listedHit(min(first + 1u, count - 1u));
  vec3 nA = normalAt(a), nB = normalAt(b);
  vec4 lowA = vec4(1.0), highA = vec4(1.0), lowB = vec4(1.0), highB = vec4(1.0);
#if FRAC_SHADOW_RAYS == 4
  bool hasC = first + 2u < count, hasD = first + 3u < count;
  Hit c = listedHit(min(first + 2u, count - 1u)), d = listedHit(min(first + 3u, count - 1u));
  vec3 nC = normalAt(c), nD = normalAt(d);
  vec4 lowC = vec4(1.0), highC = vec4(1.0), lowD = vec4(1.0), highD = vec4(1.0);
#endif
  int lights = int(perPixel.lightColor.w);
  for (int k = 0; k < lights; ++k) {
    float tanHalfSoftness = perPixel.lights[2 * k + 1].w;  // < 0: no shadows
    if (tanHalfSoftness < 0.0) continue;
    ShadowRays rays;
    startShadowRay(rays, 0, a, nA, k);
    startShadowRay(rays, 1, b, nB, k);
#if FRAC_SHADOW_RAYS == 4
    startShadowRay(rays, 2, c, nC, k);
    startShadowRay(rays, 3, d, nD, k);
    vec4 s = marchShadowQuad(rays, tanHalfSoftness);
    keep(lowC, highC, k, s.z);
    keep(lowD, highD, k, s.w);
#else
    idleShadowRay(rays, 2);
    idleShadowRay(rays, 3);
    vec2 s = marchShadowPair(rays, tanHalfSoftness);
#endif
    keep(lowA, highA, k, s.x);
    keep(lowB, highB, k, s.y);
  }
  imageStore(gShadow, a.pixel, lowA);
  if (hasB) imageStore(gShadow, b.pixel, lowB);
#if FRAC_SHADOW_RAYS == 4
  if (hasC) imageStore(gShadow, c.pixel, lowC);
  if (hasD) imageStore(gShadow, d.pixel, lowD);
#endif
  if (perPixel.shadowImages.y != 0.0) {  // else gShadowMore may be a texel (RendererOptions)
    imageStore(gShadowMore, a.pixel, highA);
    if (hasB) imageStore(gShadowMore, b.pixel, highB);
#if FRAC_SHADOW_RAYS == 4
    if (hasC) imageStore(gShadowMore, c.pixel, highC);
    if (hasD) imageStore(gShadowMore, d.pixel, highD);
#endif
  }
}
