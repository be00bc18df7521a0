// Which invocation of an 8x8 workgroup this one stands for, in the cone pass (march_cone.comp),
// whose invocations take very different times. lavapipe runs 8 consecutive invocations (x
// fastest) as the lanes of one SIMD row, and a row runs as long as its slowest lane. With the
// identity a row is 8 columns of one row of invocations: with two cones per invocation one
// above the other, a strip of blocks 8 wide and 2 high. Here a row gets 4 columns of two rows
// instead, with two cones an invocation a square of 4x4 blocks, with eight (two columns of four)
// one of 8x8: neighbours whose cones are alike. (The march took its rows
// the same way, one 4x4 block each, until it ran over the cone's list of blocks, which gives it
// a block a row directly: step 9 of docs/shading.md.) A GPU's warp of 32 still covers 8 columns of 4 rows, as with the identity.
uvec2 invocationInGroup() {
#if FRAC_WORKGROUP_SIZE == 8
  uint index = gl_LocalInvocationIndex;
  uint row = index >> 3u, lane = index & 7u;
  return uvec2((row & 1u) * 4u + (lane & 3u), (row >> 1u) * 2u + (lane >> 2u));
#else
  return gl_LocalInvocationID.xy;
#endif
}
