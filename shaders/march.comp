#version 450
#extension GL_GOOGLE_cpp_style_line_directive : require
// March pass: sphere-trace one ray per pixel of a tile and write the G-buffer.
//@include "shared/frame_abi.h"
layout(local_size_x = FRAC_WORKGROUP_SIZE, local_size_y = FRAC_WORKGROUP_SIZE) in;

layout(std140, set = 0, binding = 0) uniform FrameBlock { FrameUniforms u; };
// x: ray distance t at the hit; y: camera-space depth (+inf on a miss); z: steps; w: 1 hit, 0 miss
layout(set = 0, binding = 1, rgba32f) uniform writeonly image2D gSurface;
layout(set = 0, binding = 2, rgba32f) uniform writeonly image2D gNormal;  // xyz: world normal
layout(set = 0, binding = 3, rgba32f) uniform writeonly image2D gAlbedo;  // rgb: linear albedo
layout(push_constant) uniform TileBlock { TilePush push; };

//@include "distance.glsl"
//@include "camera.glsl"

void main() {
  ivec2 local = ivec2(gl_GlobalInvocationID.xy);
  if (any(greaterThanEqual(local, push.tile.zw))) return;
  ivec2 pixel = push.tile.xy + local;

  vec3 origin = u.cameraPosition.xyz;
  vec3 dir = primaryRay(vec2(pixel) + 0.5);
  float coneFactor = u.march.x;
  float maxDistance = u.march.y;

  // Stop rules of the seed: hit when the DE falls below the pixel cone at t; miss beyond
  // max_distance or when the steps run out.
  float t = 0.0;
  bool hit = false;
  int steps = 0;
  for (int i = 0; i < u.sizes.z; ++i) {
    float dist = distanceEstimate(origin + t * dir);
    steps = i + 1;
    if (dist < t * coneFactor) {
      hit = true;
      break;
    }
    t += dist;
    if (t > maxDistance) break;
  }

  const float inf = uintBitsToFloat(0x7f800000u);
  if (!hit) {
    imageStore(gSurface, pixel, vec4(t, inf, float(steps), 0.0));
    imageStore(gNormal, pixel, vec4(0.0));
    imageStore(gAlbedo, pixel, vec4(0.0));
    return;
  }
  vec3 position = origin + t * dir;
  float h = max(0.5 * t * coneFactor, 1e-6);  // fractal::normalStep
  vec3 n = surfaceNormal(position, h);
  vec3 albedo = u.albedo.rgb;
  if (u.flags.y == 1) {
    vec3 w = orbitTrapWeights(position);
    albedo = w.x * u.trapColors[0].rgb + w.y * u.trapColors[1].rgb + w.z * u.trapColors[2].rgb;
  }
  imageStore(gSurface, pixel, vec4(t, t * dot(dir, u.cameraForward.xyz), float(steps), 1.0));
  imageStore(gNormal, pixel, vec4(n, 0.0));
  imageStore(gAlbedo, pixel, vec4(albedo, 0.0));
}
