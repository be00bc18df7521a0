#version 450
#extension GL_GOOGLE_cpp_style_line_directive : require
// Shade pass: Phong (not Blinn-Phong) for up to FRAC_MAX_LIGHTS directional or point lights,
// each times its shadow where it has shadows (gShadow, gShadowMore: shadow.comp), the ambient
// term coloured by the sky light where the frame has one (the seed's formula exactly for one
// directional light without shadows or the sky),
// over the G-buffer and the AO image, for one anti-aliasing sample, accumulated into the
// frame's output images. Output colour is premultiplied scene-linear RGBA without the
// background (the EXR contract); alpha is coverage (times the fog's transmittance).
//
// With N samples, the last one (index N - 1) writes the averages. What each output holds:
//   accColor:    rgb premultiplied colour, a coverage                            (average)
//   accAlbedo:   rgb albedo (0 on a miss), w AO (1 on a miss)                    (average)
//   accSurface:  x depth of the front-most hit (+inf: none), y march steps (average),
//                z light 0's shadow (average; 1 on a miss and without its shadows), w 0
//   accNormal:   xyz normal of the front-most hit, w 0
//   accTrap:     xyz trap values of the front-most hit, w 0
//   accPosition: xyz world-space position of the front-most hit (0: none), w 0
// Averages for what filters like colour; the front-most sample for what is data (depth,
// normals, trap values, positions), which an average across a silhouette would turn into
// nonsense. The AOV outputs are the images of engine/core/aovs.h's table (each row says which
// image and components hold it and how its samples combine), by its names (kAovImageNames).
// They exist only where the renderer wants AOVs (an EXR); display outputs need accColor
// alone, and without FRAC_AOV_OUTPUTS the images are neither bound nor written. The
// declarations are generated (shader::shadeBindings).
//@inject AOV_OUTPUTS
//@include "shared/frame_abi.h"
layout(local_size_x = FRAC_WORKGROUP_SIZE, local_size_y = FRAC_WORKGROUP_SIZE) in;

//@include "frame_blocks.glsl"
//@inject BINDINGS
layout(push_constant) uniform PassBlock { PassPush push; };

//@include "gbuffer.glsl"
//@include "camera.glsl"
//@include "hit.glsl"
//@include "palette.glsl"
//@include "coloring.glsl"
//@include "hit_list.glsl"

// The glow of a ray whose smallest DE was d (gGlow, march.comp): strength * exp(-falloff d),
// lowered by exp(-FRAC_GLOW_REACH) and rescaled so that it reaches 0 where the march stops
// looking (u.glowReach: the cone pass hands over there, the bounding sphere is grown to it).
vec3 glowAt(float d) {
  const float tail = exp(-FRAC_GLOW_REACH);
  float g = max(exp(-perPixel.glow.w * d) - tail, 0.0) / (1.0 - tail);
  return perPixel.glow.rgb * g;
}

#if FRAC_AOV_OUTPUTS
// This sample's AOVs into the AOV outputs: albedo and AO (w), the steps and the shadow summed
// (averaged by the last sample), depth, normal, trap values and position from the front-most
// sample so far. depthStepsShadow: x depth (+inf on a miss), y march steps, z light 0's shadow.
void accumulateAovs(ivec2 pixel, bool first, bool average, float inverse, vec4 albedoAo, vec3 depthStepsShadow,
                    vec3 n, vec3 trap, vec3 position) {
  vec4 sumAlbedo = albedoAo, sumSurface = vec4(depthStepsShadow, 0.0);
  vec4 closestNormal = vec4(n, 0.0), closestTrap = vec4(trap, 0.0), closestPosition = vec4(position, 0.0);
  if (!first) {
    sumAlbedo += imageLoad(accAlbedo, pixel);
    vec4 previous = imageLoad(accSurface, pixel);
    sumSurface.yz += previous.yz;
    if (!(depthStepsShadow.x < previous.x)) {  // the earlier sample stays the front-most one on a tie
      sumSurface.x = previous.x;
      closestNormal = imageLoad(accNormal, pixel);
      closestTrap = imageLoad(accTrap, pixel);
      closestPosition = imageLoad(accPosition, pixel);
    }
  }
  if (average) {
    sumAlbedo *= inverse;
    sumSurface.yz *= inverse;
  }
  imageStore(accAlbedo, pixel, sumAlbedo);
  imageStore(accSurface, pixel, sumSurface);
  imageStore(accNormal, pixel, closestNormal);
  imageStore(accTrap, pixel, closestTrap);
  imageStore(accPosition, pixel, closestPosition);
}
#endif

void main() {
  // Over the hit list (push.modes.y 1: one sample and no AOVs, the misses' colour a clear to 0
  // by the renderer; hit_list.glsl says why) or the tile.
  ivec2 pixel;
  if (!passPixel(push.modes.y != 0, push.tile, pixel)) return;

  vec4 surface = imageLoad(gSurface, pixel);
  bool hit = surfaceHit(surface, push.modes.w);
  vec4 color = vec4(0.0);
  vec3 albedo = vec3(0.0);
  float ao = 1.0;  // 1 = unoccluded
  vec3 n = vec3(0.0), trap = vec3(0.0), position = vec3(0.0);
  float shadowOfLight0 = 1.0;
  if (hit) {
    // Stored as half floats: lavapipe's conversion came back up to 6e-4 short of unit length.
    n = normalize(imageLoad(gNormal, pixel).xyz);
    trap = imageLoad(gTrap, pixel).xyz;
    albedo = albedoFromTrap(trap);
    if (u.flags.z != FRAC_AO_OFF) ao = imageLoad(aoImage, pixel).x;
    Hit h = hitAt(pixel, surface);
    position = h.position;
    vec3 light = perPixel.lightColor.rgb * perPixel.lightDirection.w;
    bool sky = perPixel.skyTop.w != 0.0;
    int lights = int(perPixel.lightColor.w);
    // Each light's shadow, where it has shadows (lights[2k + 1].w >= 0; shadow.comp wrote it).
    vec4 shadowLow = perPixel.shadowImages.x != 0.0 ? imageLoad(gShadow, pixel) : vec4(1.0);
    vec4 shadowHigh = perPixel.shadowImages.y != 0.0 ? imageLoad(gShadowMore, pixel) : vec4(1.0);
    if (perPixel.lights[1].w >= 0.0) shadowOfLight0 = shadowLow.x;
    vec3 rgb;
    if (!sky && lights == 1 && perPixel.lights[0].w == 0.0 && perPixel.lights[1].w < 0.0) {
      // The seed's: one directional light without shadows, whose colour the ambient term takes too.
      vec3 toLight = -perPixel.lightDirection.xyz;  // the light travels along lightDirection
      float diffuse = max(0.0, dot(n, toLight));
      float specular = pow(max(0.0, dot(reflect(h.ray.dir, n), toLight)), perPixel.shading.w);
      rgb = albedo * light * (ao * perPixel.shading.x + perPixel.shading.y * diffuse + perPixel.shading.z * specular);
    } else {
      // The ambient term in the sky's colour along the normal (else light 0's), then each
      // light's Phong times its shadow: a point light's direction from the hit and its 1/d^2 falloff.
      vec3 ambientLight = sky ? mix(perPixel.skyBottom.rgb, perPixel.skyTop.rgb, 0.5 + 0.5 * dot(n, perPixel.skyUp.xyz))
                              : light;
      vec3 direct = vec3(0.0);
      vec3 reflected = reflect(h.ray.dir, n);
      for (int k = 0; k < lights; ++k) {
        vec4 where = perPixel.lights[2 * k];
        vec4 colorShadows = perPixel.lights[2 * k + 1];
        vec3 radiance = colorShadows.rgb;
        if (colorShadows.w >= 0.0)
          radiance *= k < 4 ? dot(shadowLow, vec4(equal(ivec4(k), ivec4(0, 1, 2, 3))))
                            : dot(shadowHigh, vec4(equal(ivec4(k), ivec4(4, 5, 6, 7))));
        vec3 toLight = -where.xyz;
        if (where.w != 0.0) {
          vec3 d = where.xyz - h.position;
          float d2 = max(dot(d, d), 1e-12);
          toLight = d * inversesqrt(d2);
          radiance /= d2;
        }
        float diffuse = max(0.0, dot(n, toLight));
        float specular = pow(max(0.0, dot(reflected, toLight)), perPixel.shading.w);
        direct += radiance * (perPixel.shading.y * diffuse + perPixel.shading.z * specular);
      }
      rgb = albedo * (ao * perPixel.shading.x * ambientLight + direct);
    }
    // Fog fades the fractal into whatever lies behind it: colour and coverage alike.
    float density = perPixel.fog.x * surface.x;
    float transmittance = u.flags.w != 0 ? exp(-density * density) : 1.0;
    color = vec4(rgb, 1.0) * transmittance;
  }
  // Glow is emission along the ray, hits and misses alike: RGB only, A stays the coverage.
  if (perPixel.glow.w > 0.0) color.rgb += glowAt(imageLoad(gGlow, pixel).x);

  int index = int(push.jitter.z), count = int(push.jitter.w);
  bool first = index == 0, average = index == count - 1 && count > 1;
  float inverse = 1.0 / float(count);
  vec4 sumColor = color;
  if (!first) sumColor += imageLoad(accColor, pixel);
  if (average) sumColor *= inverse;
  imageStore(accColor, pixel, sumColor);
#if FRAC_AOV_OUTPUTS
  accumulateAovs(pixel, first, average, inverse, vec4(albedo, ao),
                 vec3(hit ? surface.y : infinity(), surfaceSteps(surface, push.modes.w), shadowOfLight0), n, trap,
                 position);
#endif
}
