// Sphere fold with squared radii: d0.x = min_radius2, d0.y = fixed_radius2, d0.z = their
// ratio fixed/min (fractal::pack). k is the seed's three cases in one: fixed/min inside the
// inner sphere, fixed/r2 between the spheres, 1 outside. As a clamp, since both arms of an
// `if` run in every SIMD row on lavapipe: the same k bit for bit (division rounds
// monotonically, and 0 < min <= fixed), and the DE faster.
// CPU twin: engine/fractal/operators/sphere_fold.cpp apply.
void sphere_fold(inout vec3 p, inout float dr, vec4 d0, vec4 d1, vec4 d2) {
  float k = clamp(d0.y / dot(p, p), 1.0, d0.z);
  p *= k;
  dr *= k;
}
