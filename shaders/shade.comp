#version 450
#extension GL_GOOGLE_cpp_style_line_directive : require
// Shade pass: the seed's Phong (not Blinn-Phong) with one directional light and no shadows,
// over the G-buffer. Output is premultiplied scene-linear RGBA; the background is not in it.
//@include "shared/frame_abi.h"
layout(local_size_x = FRAC_WORKGROUP_SIZE, local_size_y = FRAC_WORKGROUP_SIZE) in;

layout(std140, set = 0, binding = 0) uniform FrameBlock { FrameUniforms u; };
layout(set = 0, binding = 1, rgba32f) uniform readonly image2D gSurface;
layout(set = 0, binding = 2, rgba32f) uniform readonly image2D gNormal;
layout(set = 0, binding = 3, rgba32f) uniform readonly image2D gAlbedo;
layout(set = 0, binding = 4, rgba32f) uniform writeonly image2D outColor;
layout(push_constant) uniform TileBlock { TilePush push; };

//@include "camera.glsl"

void main() {
  ivec2 local = ivec2(gl_GlobalInvocationID.xy);
  if (any(greaterThanEqual(local, push.tile.zw))) return;
  ivec2 pixel = push.tile.xy + local;

  vec4 surface = imageLoad(gSurface, pixel);
  if (surface.w == 0.0) {
    imageStore(outColor, pixel, vec4(0.0));
    return;
  }
  vec3 n = imageLoad(gNormal, pixel).xyz;
  vec3 albedo = imageLoad(gAlbedo, pixel).rgb;
  vec3 rayDir = primaryRay(vec2(pixel) + 0.5);
  vec3 toLight = -u.lightDirection.xyz;  // the light travels along lightDirection
  float ao = 1.0;                        // 1 = unoccluded (the AO pass comes with the shading issue)
  float diffuse = max(0.0, dot(n, toLight));
  float specular = pow(max(0.0, dot(reflect(rayDir, n), toLight)), u.shading.w);
  vec3 light = u.lightColor.rgb * u.lightDirection.w;
  vec3 rgb = albedo * light * (ao * u.shading.x + u.shading.y * diffuse + u.shading.z * specular);
  imageStore(outColor, pixel, vec4(rgb, 1.0));
}
