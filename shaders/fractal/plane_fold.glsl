// Plane fold: reflect p through the plane dot(p, n) = d0.w, unit normal d0.xyz, when on its
// negative side. Written without an `if` (elsewhere it subtracts a zero): lavapipe runs both
// arms of an `if` in every SIMD row and then blends them, so the compare and the three blends
// were pure cost; the same p bit for bit but the sign of a zero, and the DE faster. Where the
// timeline leaves `distance` at 0 the generated call passes d0.w as a literal 0 (ParamSpec
// packedAt), and the subtraction folds away: reading it from the uniform block cost the DE
// loop a register all through (docs/performance.md, "Figures behind the code").
// CPU twin: engine/fractal/operators/plane_fold.cpp apply.
void plane_fold(inout vec3 p, inout float dr, vec4 d0, vec4 d1, vec4 d2) {
  vec3 n = d0.xyz;
  p -= 2.0 * min(dot(p, n) - d0.w, 0.0) * n;
}
