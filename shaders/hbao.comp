#version 450
#extension GL_GOOGLE_cpp_style_line_directive : require
// HBAO pass: horizon-based ambient occlusion over the G-buffer, after Bavoil, Sainz &
// Dimitrov, "Image-Space Horizon-Based Ambient Occlusion" (SIGGRAPH 2008).
//
// Per pixel: `directions` screen-space directions, rotated by a fixed per-pixel pattern;
// along each, `steps` samples out to the world-space radius projected to pixels. Elevations
// are measured from the tangent plane of the G-buffer normal (a fractal's depth buffer is
// too discontinuous to reconstruct tangents from), so the tangent angle t(theta) is the
// angle bias. Whenever a sample raises the horizon h, the occlusion grows by
// W(r) (sin h - sin h_previous) with the attenuation W(r) = 1 - r^2 / R^2; the result is
// averaged over directions, divided by 1 - sin(bias) (a direction blocked up to the zenith
// counts 1), and ao = clamp(1 - strength * occlusion, 0, 1). Defaults tuned against the
// DE-based AO: docs/shading.md, "How close HBAO gets".
//@include "shared/frame_abi.h"
layout(local_size_x = FRAC_WORKGROUP_SIZE, local_size_y = FRAC_WORKGROUP_SIZE) in;

//@include "frame_blocks.glsl"
//@inject BINDINGS
layout(push_constant) uniform PassBlock { PassPush push; };

//@include "gbuffer.glsl"
//@include "camera.glsl"
//@include "hit_list.glsl"

// The fixed per-pixel pattern: interleaved gradient noise (Jimenez 2014), shifted per
// anti-aliasing sample so that the samples' patterns average out. No random seed anywhere:
// the same frame gives the same bits.
float interleavedGradientNoise(vec2 pixel) {
  return fract(52.9829189 * fract(dot(pixel, vec2(0.06711056, 0.00583715))));
}

// World position of the G-buffer sample at `pixel` (depth along the view axis).
vec3 worldPosition(ivec2 pixel, float depth) {
  return pointAtDepth(cameraRay(pixel, push.jitter), depth);
}

void main() {
  // Over the hit list (push.modes.y 1; the march wrote the misses' texels) or the tile.
  ivec2 pixel;
  if (!passPixel(push.modes.y != 0, push.tile, pixel)) return;

  vec4 surface = imageLoad(gSurface, pixel);
  if (!surfaceHit(surface, push.modes.w)) {
    imageStore(aoImage, pixel, vec4(1.0, infinity(), 0.0, 0.0));
    return;
  }
  vec3 n = imageLoad(gNormal, pixel).xyz;
  float depth = surface.y;
  vec3 p = worldPosition(pixel, depth);

  float radius = perPixel.ao.x;
  float radiusPixels = radius * perPixel.march.z / depth;  // focal length in pixels / depth
  int directions = u.aoCounts.x, steps = u.aoCounts.y;
  float occlusion = 0.0;
  // Below a pixel there is nothing on screen to find.
  if (radius > 0.0 && radiusPixels >= 1.0) {
    float inverseRadius2 = 1.0 / (radius * radius);
    float sinBias = perPixel.ao.z;
    float stepPixels = radiusPixels / float(steps);
    float sampleShift = 5.588238 * push.jitter.z;  // per AA sample (Jimenez's per-frame shift)
    float rotation = interleavedGradientNoise(vec2(pixel) + sampleShift);
    float startOffset = interleavedGradientNoise(vec2(pixel.y, pixel.x) + 0.5 * sampleShift + 17.0);
    ivec2 size = u.sizes.xy;
    for (int d = 0; d < directions; ++d) {
      float angle = (float(d) + rotation) * (6.28318530718 / float(directions));
      vec2 direction = vec2(cos(angle), sin(angle));
      float sinHorizon = sinBias;
      for (int s = 0; s < steps; ++s) {
        // At least one pixel out: the pixel itself says nothing about its surroundings.
        float distancePixels = max((float(s) + startOffset) * stepPixels, 1.0);
        ivec2 q = ivec2(floor(vec2(pixel) + 0.5 + direction * distancePixels));
        if (any(lessThan(q, ivec2(0))) || any(greaterThanEqual(q, size))) break;  // off screen: unknown
        vec4 other = imageLoad(gSurface, q);
        if (!surfaceHit(other, push.modes.w)) continue;  // background occludes nothing
        vec3 v = worldPosition(q, other.y) - p;
        float r2 = dot(v, v);
        if (r2 >= radius * radius || r2 == 0.0) continue;
        float sinElevation = dot(n, v) * inversesqrt(r2);
        if (sinElevation > sinHorizon) {
          occlusion += (1.0 - r2 * inverseRadius2) * (sinElevation - sinHorizon);
          sinHorizon = sinElevation;
        }
      }
    }
    occlusion /= float(directions) * (1.0 - sinBias);  // a direction blocked to the zenith counts 1
  }
  float ao = clamp(1.0 - perPixel.ao.y * occlusion, 0.0, 1.0);
  imageStore(aoImage, pixel, vec4(ao, depth, octEncode(n)));
}
