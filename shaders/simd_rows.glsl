// Which invocation of an 8x8 workgroup this one stands for, for the passes whose invocations
// take very different times (march.comp, march_cone.comp). lavapipe runs 8 consecutive
// invocations (x fastest) as the lanes of one SIMD row, and a row runs as long as its slowest
// lane. With the identity a row is 8 columns of one row of invocations: with two rays (or
// cones) per invocation one above the other, a strip 8 wide and 2 high. Here a row gets 4
// columns of two rows instead, a square 4x4: neighbours whose rays are alike (in the march,
// exactly one of the cone's 4x4 blocks, whose rays all start where its cone handed over).
// Devils-axis 1280x720, two rays an invocation: march 126 -> 119 ms, pixels the same. A GPU's
// warp of 32 still covers 8 columns of 4 rows, as with the identity.
uvec2 invocationInGroup() {
#if FRAC_WORKGROUP_SIZE == 8
  uint index = gl_LocalInvocationIndex;
  uint row = index >> 3u, lane = index & 7u;
  return uvec2((row & 1u) * 4u + (lane & 3u), (row >> 1u) * 2u + (lane >> 2u));
#else
  return gl_LocalInvocationID.xy;
#endif
}
