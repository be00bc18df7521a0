// The one definition of the data C++ hands the compute shaders. Included by engine/render
// (C++, with static_asserts on the layout) and by the shaders (GLSL: one buffer seen as a std140
// uniform block and as a std430 storage buffer, shaders/frame_blocks.glsl). Every member is a
// 16-byte vector, so std140, std430 and C++ agree without padding rules.
#ifndef FRACALEIDO_FRAME_ABI_H
#define FRACALEIDO_FRAME_ABI_H

#define FRAC_MAX_OPERATORS 32
#define FRAC_OPERATOR_SLOTS 3    // vec4s per operator; must equal fractal::kOperatorSlots
#define FRAC_EXTENSION_SLOTS 16  // vec4s reserved for new frame fields (FrameUniforms::extension)
#define FRAC_WORKGROUP_SIZE 8    // 8x8 workgroups measured best on lavapipe (docs/performance.md)
// Invocations of a workgroup over a list (the hit list's passes, the probe, the bench kernel):
// as many as an 8x8 one, so the image passes that also run over the hit list keep their size.
#define FRAC_LIST_WORKGROUP (FRAC_WORKGROUP_SIZE * FRAC_WORKGROUP_SIZE)
#define FRAC_MAX_SAMPLES 64        // anti-aliasing samples per pixel
#define FRAC_MAX_GRADIENT_STOPS 8  // must equal fractal::kMaxGradientStops
#define FRAC_MAX_LIGHTS 8          // must equal scene::kMaxLights
#define FRAC_MAX_BLUR_RADIUS 16
// Glow ends where falloff * DE reaches this: exp(-5) is 0.7 % (shade.comp glowAt).
#define FRAC_GLOW_REACH 5.0
#define FRAC_CONE_BLOCK 4           // pixels a side of the blocks march_cone.comp marches one cone for
#define FRAC_SURFACE_WORKGROUP 64   // surface.comp's invocations per workgroup
#define FRAC_SURFACE_HITS 2         // hits per surface.comp invocation (two DE chains, as the march's)
#define FRAC_HIT_LIST_HEADER 8      // uints before the hit list's pixels (shaders/hit_list.glsl):
#define FRAC_HIT_LIST_GROUPS 0      //   [0..2] the surface pass's indirect workgroup counts
#define FRAC_HIT_LIST_COUNT 3       //   [3] the hits so far
#define FRAC_HIT_LIST_TILE_START 4  //   [4] the first hit of the tile being marched
#define FRAC_MARCH_REST_PARTS 5     // parts of a march in parts after the first (march.comp)
#define FRAC_BLOCK_LIST_HEADER \
  (4 + 4 * FRAC_MARCH_REST_PARTS)              // uints before the block list's blocks (shaders/block_list.glsl):
#define FRAC_BLOCK_LIST_GROUPS 0               //   [0..2] the march's indirect workgroup counts
#define FRAC_BLOCK_LIST_COUNT 3                //   [3] the blocks so far
#define FRAC_RAY_LIST_GROUPS(k) (4 + 4 * (k))  // [4 + 4k + 0..2] rest part k's indirect workgroup counts
#define FRAC_RAY_LIST_COUNT(k) (7 + 4 * (k))   // [7 + 4k] the rays the part before it left going
#define FRAC_MARCH_GROUP_BLOCKS 8              // blocks per march.comp workgroup
#define FRAC_MARCH_GROUP_RAYS \
  (FRAC_MARCH_GROUP_BLOCKS * FRAC_CONE_BLOCK * FRAC_CONE_BLOCK)  // rays per workgroup of a rest part
#define FRAC_MARCH_ROUND_TURNS 4         // the first part's turns come in rounds of this many (march.comp)
#define FRAC_MARCH_FIRST_ROUNDS 4        // its rounds before the rays still going move on (16 turns) ...
#define FRAC_MARCH_FIRST_ROUNDS_EARLY 8  // ... or at most, where a SIMD row may end them early
#define FRAC_MARCH_REST_TURNS 8          // turns of each rest part but the last, which goes on to the end
#define FRAC_CONTINUATION_PITCH 1024     // a continued ray's pixel in its tile: x + y * this (tiles no larger)
#define FRAC_CONTINUATION_WIDTH 1024     // texels a row of the continuation image (a power of two)

// flags.y: how the march colours a hit (scene::ColoringMode).
#define FRAC_COLORING_SOLID 0
#define FRAC_COLORING_ORBIT_TRAP 1
#define FRAC_COLORING_ORIGIN_TRAP 2
#define FRAC_COLORING_PLANE_TRAP 3
#define FRAC_COLORING_POINT_TRAP 4
// flags.z: which ambient occlusion the frame gets.
#define FRAC_AO_OFF 0
#define FRAC_AO_HBAO 1
#define FRAC_AO_DE 2

#ifdef __cplusplus
#include <cstdint>
#include <glm/vec4.hpp>
namespace fracaleido::abi {
using vec4 = glm::vec4;
using ivec4 = glm::ivec4;
#endif

struct FrameUniforms {
  vec4 cameraPosition;  // xyz: world position; w: the fractal's bounding radius (0: none)
  vec4 cameraForward;   // xyz: unit view axis; w: tan(fov/2)
  vec4 cameraRight;     // xyz: unit right; w: aspect (width / height)
  vec4 cameraUp;        // xyz: unit up (orthogonal); w: 1 to march the cone pass, 0 to hand over at once
                        // (render::RendererOptions::coneMarch)
  vec4 march;           // x: cone factor (pixel_angle / detail); y: max distance; z: focal length in pixels;
                        // w: over-relaxation omega (1: plain sphere tracing)
  ivec4 sizes;          // x: width; y: height; z: max steps; w: iterations
  vec4 fractal;         // xyz: offset; w: scale
  ivec4 flags;          // x: 1 if offset is the position; y: FRAC_COLORING_*; z: FRAC_AO_*; w: 1 with fog
  vec4 lightDirection;  // xyz: unit direction the light travels; w: intensity
  vec4 lightColor;      // rgb: linear colour (light 0, as lightDirection); w: the number of lights
  vec4 shading;         // x: ambient; y: diffuse; z: specular; w: shininess
  vec4 albedo;          // rgb: linear solid colour; w: unused
  vec4 trapColors[3];   // rgb: linear orbit-trap colours c1, c2, c3
  vec4 trapPoint;       // xyz: the point trap's point; w: unused
  vec4 trapPlane;       // xyz: the plane trap's unit normal; w: its distance from the origin
  vec4 paletteA;        // xyz: cosine palette a (sRGB-encoded); w: trap distance -> palette t: frequency
  vec4 paletteB;        // xyz: cosine palette b; w: palette t offset
  vec4 paletteC;        // xyz: cosine palette c; w: the gradient's stop count (0: no gradient)
  vec4 paletteD;        // xyz: cosine palette d; w: unused
  vec4 ao;              // x: radius (world); y: strength; z: sin(angle bias); w: blur sharpness
  ivec4 aoCounts;       // x: HBAO directions; y: steps (HBAO: per direction; DE: along the normal);
                        // z: blur radius; w: unused
  vec4 fog;             // x: density per world unit; yzw: unused
  // Room to grow: a new camera, light or shading field takes the next of the extension slots
  // (and renames it, as the sky's three did), so adding one never moves the operator data or
  // any field before it.
  vec4 skyTop;        // rgb: linear top colour times intensity; w: 1 with the sky light, 0 without
  vec4 skyBottom;     // rgb: linear bottom colour times intensity; w: unused
  vec4 skyUp;         // xyz: the camera's unit up (the gradient's axis); w: unused
  vec4 glow;          // rgb: linear glow colour times strength; w: falloff (0: no glow)
  vec4 glowReach;     // x: the DE beyond which there is no glow (FRAC_GLOW_REACH / falloff); yzw: unused
  vec4 shadowImages;  // x: 1 when one of lights 0-3 has shadows (gShadow holds them), y: 1 when one of
                      // lights 4-7 has (gShadowMore); zw: unused. Else the image may be a texel: not read.
  vec4 lensShear;     // xyz: added to every view ray (camera.glsl viewRay): a thin lens's sample,
                      // scene::throughLens (cameraPosition is then the lens point); 0 for a pinhole
  vec4 extension[FRAC_EXTENSION_SLOTS - 7];
  vec4 operatorData[FRAC_MAX_OPERATORS * FRAC_OPERATOR_SLOTS];
  // x, y: the first and last iteration operator k applies in (fractal::IterationRange; read only
  // for the operators with a range, shader::operatorCalls); zw unused.
  ivec4 operatorIterations[FRAC_MAX_OPERATORS];
  // The colour gradient's stops (coloring.gradient; paletteC.w of them, 0 for none): rgb
  // linear colour, w its position in 0..1, in increasing order.
  vec4 gradientStops[FRAC_MAX_GRADIENT_STOPS];
  // Every light (lightColor.w of them): [2k] xyz the direction it travels (w 0) or a point
  // light's position (w 1); [2k + 1] rgb linear colour times intensity, w tan(softness / 2)
  // with shadows (0: hard), -1 without (shadow.comp).
  vec4 lights[2 * FRAC_MAX_LIGHTS];
};

// Push constants of the distance probe: tile.x is the number of points.
struct TilePush {
  ivec4 tile;
};

// Push constants of the frame's passes (march, HBAO, shade): which pixels this dispatch
// covers and which anti-aliasing sample it renders.
struct PassPush {
  ivec4 tile;   // xy: first pixel of the tile; zw: tile size in pixels
  vec4 jitter;  // xy: the sample's position inside its pixel, in [0, 1)^2; z: sample index; w: sample count
  ivec4 modes;  // x: the cone pass lists every block for the march (1; RendererOptions::marchEveryBlock);
                // y: HBAO and shade over the hit list (1) or the tile (0); z: which rest part of a
                // march in parts (march.comp, phase 2); w: the sample's stamp of gSurface (gbuffer.glsl)
};

// Push constants of the AO blur: one axis of the separable filter per dispatch.
struct BlurPush {
  ivec4 tile;  // as PassPush
  ivec4 axis;  // xy: (1, 0) for the horizontal pass, (0, 1) for the vertical one; z: over the hit list (1)
               // or the tile (0); w unused
};

#ifdef __cplusplus
static_assert(sizeof(FrameUniforms) == 16 * (24 + FRAC_EXTENSION_SLOTS + FRAC_MAX_OPERATORS * FRAC_OPERATOR_SLOTS +
                                             FRAC_MAX_OPERATORS + FRAC_MAX_GRADIENT_STOPS + 2 * FRAC_MAX_LIGHTS));
static_assert(sizeof(TilePush) == 16 && sizeof(PassPush) == 48 && sizeof(BlurPush) == 32);
}  // namespace fracaleido::abi
#endif

#endif  // FRACALEIDO_FRAME_ABI_H
