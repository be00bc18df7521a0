#version 450
#extension GL_GOOGLE_cpp_style_line_directive : require
// Benchmark kernel (tools/bench/harness/de_ceiling.h): the march's distance estimator with
// nothing around it. Each invocation sphere-traces FRAC_MARCH_RAYS rays from a sphere of
// radius push.tile.y (float bits) toward the origin, through the same distanceEstimatePair /
// distanceEstimateQuad as march.comp, for push.tile.x steps, and never stops early: no lane
// of a SIMD row waits for another, and no hit test, step logic or G-buffer store runs beside
// the DE. Its FLOP rate is the ceiling of the march kernel's on the device. Each step depends
// on the DE before it, as a ray's do. sink[i]: the rays' last DEs (x, y; z, w with four);
// with eight, sink[2i] the first four's and sink[2i + 1] the last four's.
//@include "shared/frame_abi.h"
//@inject MARCH_RAYS
layout(local_size_x = FRAC_LIST_WORKGROUP) in;

layout(std140, set = 0, binding = 0) uniform FrameBlock { FrameUniforms u; };
layout(std430, set = 0, binding = 1) writeonly buffer Sink { vec4 sink[]; };
layout(push_constant) uniform TileBlock { TilePush push; };  // tile.x: steps; tile.y: start radius (float bits)

//@include "distance.glsl"

// Ray k of invocation `index` starts on the sphere (a golden-angle spiral over the
// invocations) and heads for the origin. The CPU twin is in tools/bench/harness/de_ceiling.cpp.
vec3 startDirection(uint index, uint k) {
  float i = float(index * uint(FRAC_MARCH_RAYS) + k) + 0.5;
  float z = 1.0 - 2.0 * fract(i * 0.000244140625);  // 4096 rings
  float phi = 2.39996323 * i;
  float r = sqrt(max(0.0, 1.0 - z * z));
  return vec3(r * cos(phi), r * sin(phi), z);
}

void main() {
  uint index = gl_GlobalInvocationID.x;
  float radius = intBitsToFloat(push.tile.y);
  vec3 dirA = startDirection(index, 0u), dirB = startDirection(index, 1u);
  float tA = 0.0, tB = 0.0;
#if FRAC_MARCH_RAYS == 8
  vec3 dirC = startDirection(index, 2u), dirD = startDirection(index, 3u);
  vec3 dirE = startDirection(index, 4u), dirF = startDirection(index, 5u);
  vec3 dirG = startDirection(index, 6u), dirH = startDirection(index, 7u);
  float tC = 0.0, tD = 0.0, tE = 0.0, tF = 0.0, tG = 0.0, tH = 0.0;
  vec4 d = vec4(0.0), last = vec4(0.0);
  int step = 0;
  do {
    d = distanceEstimateOct(dirA * (radius - tA), dirB * (radius - tB), dirC * (radius - tC), dirD * (radius - tD),
                            dirE * (radius - tE), dirF * (radius - tF), dirG * (radius - tG), dirH * (radius - tH),
                            last);
    tA += d.x;
    tB += d.y;
    tC += d.z;
    tD += d.w;
    tE += last.x;
    tF += last.y;
    tG += last.z;
    tH += last.w;
  } while (++step < push.tile.x);
  sink[2u * index] = d;
  sink[2u * index + 1u] = last;
#elif FRAC_MARCH_RAYS == 4
  vec3 dirC = startDirection(index, 2u), dirD = startDirection(index, 3u);
  float tC = 0.0, tD = 0.0;
  vec4 d = vec4(0.0);
  int step = 0;
  do {
    d = distanceEstimateQuad(dirA * (radius - tA), dirB * (radius - tB), dirC * (radius - tC), dirD * (radius - tD));
    tA += d.x;
    tB += d.y;
    tC += d.z;
    tD += d.w;
  } while (++step < push.tile.x);  // tested at the bottom, as the march's (distance.glsl); steps >= 1
  sink[index] = d;
#else
  vec2 d = vec2(0.0);
  int step = 0;
  do {
    d = distanceEstimatePair(dirA * (radius - tA), dirB * (radius - tB));
    tA += d.x;
    tB += d.y;
  } while (++step < push.tile.x);
  sink[index] = vec4(d, 0.0, 0.0);
#endif
}
