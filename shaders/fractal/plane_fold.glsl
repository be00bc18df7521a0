// Plane fold: reflect p through the plane with unit normal d0.xyz when on its negative side.
// CPU twin: engine/fractal/operators.cpp apply(PlaneFold).
void plane_fold(inout vec3 p, inout float dr, vec4 d0, vec4 d1, vec4 d2) {
  vec3 n = d0.xyz;
  float t = dot(p, n);
  if (t < 0.0) p -= 2.0 * t * n;
}
