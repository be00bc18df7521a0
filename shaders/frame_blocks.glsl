// The frame's numbers (shared/frame_abi.h FrameUniforms), bound twice: binding 0 as a uniform
// block `u`, binding 1, the same buffer, as a read-only storage buffer `perPixel`.
//
// Why two views: lavapipe (Mesa 22.3, lvp_inline_uniforms.c) compiles a variant of a shader
// for the values of the uniform-block words that decide its branches and loop exits or that
// it reuses often, and compiles again whenever one of them changes. On values that stay put
// for a whole render that is a large gain: with the DE loop's counts, flags and fractal
// numbers in the uniform view the march is much faster than with all of them in a storage
// buffer (the specialised variant and lavapipe's cheaper uniform loads together). On the
// camera it was a compile at every frame of a camera move (both measured: docs/performance.md,
// "Figures behind the code"). Storage buffers are never specialised on, so:
//   `u`        the DE loop's and the march loop's numbers: counts (sizes, aoCounts), flags,
//              fractal, operatorData, trapPoint, trapPlane, and march.w (over-relaxation);
//   `perPixel` everything read once per pixel or sample, the camera, the march's cone and
//              distances, light, shading, colours, AO and fog, which animations change.
// The two have one layout: FrameUniforms holds vec4s only, laid out alike by std140 and std430.
layout(std140, set = 0, binding = 0) uniform FrameBlock { FrameUniforms u; };
layout(std430, set = 0, binding = 1) restrict readonly buffer FrameView { FrameUniforms perPixel; };
