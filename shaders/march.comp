#version 450
#extension GL_GOOGLE_cpp_style_line_directive : require
// March pass: sphere-trace one ray per pixel of a tile, for one anti-aliasing sample, and
// write the G-buffer (gbuffer.glsl). In `ao.mode: de` it also writes the AO image: DE-based
// AO needs the distance estimator, which only the shaders generated for the stack have.
//@include "shared/frame_abi.h"
layout(local_size_x = FRAC_WORKGROUP_SIZE, local_size_y = FRAC_WORKGROUP_SIZE) in;

//@include "frame_blocks.glsl"
layout(set = 0, binding = 2, rgba32f) uniform writeonly image2D gSurface;
layout(set = 0, binding = 3, rgba32f) uniform writeonly image2D gNormal;
layout(set = 0, binding = 4, rgba32f) uniform writeonly image2D gTrap;
layout(set = 0, binding = 5, rgba32f) uniform writeonly image2D aoImage;
layout(push_constant) uniform PassBlock { PassPush push; };

//@include "gbuffer.glsl"
//@include "distance.glsl"
//@include "ambient_occlusion_de.glsl"
//@include "camera.glsl"

// What the colouring needs from the hit point (gbuffer.glsl, gTrap).
vec3 trapValues(vec3 position) {
  int mode = u.flags.y;
  if (mode == FRAC_COLORING_ORBIT_TRAP) return orbitTrapWeights(position);
  if (mode == FRAC_COLORING_SOLID) return vec3(0.0);
  vec3 traps;
  distanceEstimateTrapped(position, traps);
  float value = mode == FRAC_COLORING_ORIGIN_TRAP ? traps.x : mode == FRAC_COLORING_PLANE_TRAP ? traps.y : traps.z;
  return vec3(value, 0.0, 0.0);
}

// Which 8x8 block of the tile this workgroup marches. lavapipe hands each of its worker
// threads one contiguous run of workgroup indices (lp_cs_tpool.c: num_iters / num_threads
// each), so with the identity mapping one thread gets the top of the tile and another the
// bottom, and whoever got the sky idles while the other marches the surface. A Weyl sequence
// (index * stride mod count, stride coprime to count near count / golden ratio) is a bijection
// that spreads every contiguous run of indices evenly over the whole tile. The product stays
// below 2^32 up to 65536 workgroups (the default 512-pixel tile has 4096); beyond, identity.
uvec2 scrambledWorkGroup() {
  uvec2 groups = gl_NumWorkGroups.xy;
  uint count = groups.x * groups.y;
  uint index = gl_WorkGroupID.y * groups.x + gl_WorkGroupID.x;
  if (count > 65536u || count < 3u) return gl_WorkGroupID.xy;
  uint stride = uint(float(count) * 0.618034);
  for (;; ++stride) {  // the next stride coprime to count: Euclid's gcd
    uint a = stride, b = count;
    while (b != 0u) {
      uint r = a % b;
      a = b;
      b = r;
    }
    if (a == 1u) break;
  }
  uint block = index * stride % count;
  return uvec2(block % groups.x, block / groups.x);
}

void main() {
  ivec2 local = ivec2(scrambledWorkGroup() * gl_WorkGroupSize.xy + gl_LocalInvocationID.xy);
  if (any(greaterThanEqual(local, push.tile.zw))) return;
  ivec2 pixel = push.tile.xy + local;

  vec3 origin = perPixel.cameraPosition.xyz;
  vec3 dir = primaryRay(vec2(pixel) + push.jitter.xy);
  float coneFactor = perPixel.march.x;
  float maxDistance = perPixel.march.y;

  // Stop rules of the seed: hit when the DE falls below the pixel cone at t; miss beyond
  // max_distance or when the steps run out. Over-relaxed (Keinert et al. 2014, "Enhanced
  // Sphere Tracing"): step omega * dist. The DE's sphere around each sample is empty, so the
  // relaxed step is safe while consecutive spheres overlap; when they do not (by at least the
  // hit threshold, so that a relaxed step never jumps the shell the seed's march would stop
  // in), go back to the plain step from the previous sample and march plainly from there on.
  // CPU twin: fractal::march.
  float omega = u.march.w;
  float t = 0.0;
  // Only the stretch of the ray inside the fractal's bounding sphere (fractal::boundingRadius:
  // no hit outside it) is marched, from where the ray enters; a ray that misses it is sky at
  // once, with no steps. CPU twin: fractal::march.
  float radius = perPixel.cameraPosition.w;
  float end = maxDistance;
  bool inside = true;
  if (radius > 0.0) {
    float b = dot(origin, dir);
    float disc = b * b - (dot(origin, origin) - radius * radius);
    float root = sqrt(max(disc, 0.0));
    inside = disc >= 0.0 && -b + root >= 0.0;
    t = max(0.0, -b - root);
    end = min(end, -b + root);
  }
  float previous = 0.0;  // the DE at the previous accepted sample
  float stepLength = 0.0;
  bool hit = false;
  int steps = 0;
  for (int i = 0; i < (inside ? u.sizes.z : 0); ++i) {
    float dist = distanceEstimate(origin + t * dir);
    steps = i + 1;
    if (omega > 1.0 && dist + previous < stepLength + t * coneFactor) {
      t += previous - stepLength;
      stepLength = previous;
      omega = 1.0;
      continue;
    }
    if (dist < t * coneFactor) {
      hit = true;
      break;
    }
    if (t + dist > end) {  // the miss is decided on the plain step, as the seed's
      t += dist;
      break;
    }
    previous = dist;
    stepLength = omega * dist;
    t += stepLength;
  }

  if (!hit) {
    imageStore(gSurface, pixel, vec4(t, infinity(), float(steps), 0.0));
    imageStore(gNormal, pixel, vec4(0.0));
    imageStore(gTrap, pixel, vec4(0.0));
    if (u.flags.z == FRAC_AO_DE) imageStore(aoImage, pixel, vec4(1.0, infinity(), 0.0, 0.0));
    return;
  }
  vec3 position = origin + t * dir;
  float h = max(0.5 * t * coneFactor, 1e-6);  // fractal::normalStep
  vec4 gradient = surfaceGradient(position, h);
  vec3 n = gradient.xyz;
  float depth = t * dot(dir, perPixel.cameraForward.xyz);
  imageStore(gSurface, pixel, vec4(t, depth, float(steps), 1.0));
  imageStore(gNormal, pixel, vec4(n, 0.0));
  imageStore(gTrap, pixel, vec4(trapValues(position), 0.0));
  if (u.flags.z == FRAC_AO_DE) {
    float ao = deAmbientOcclusion(position, n, gradient.w, perPixel.ao.x, u.aoCounts.y, perPixel.ao.y);
    imageStore(aoImage, pixel, vec4(ao, depth, octEncode(n)));
  }
}
