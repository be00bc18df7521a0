// Sphere fold with squared radii: d0.x = min_radius2, d0.y = fixed_radius2.
// CPU twin: engine/fractal/operators.cpp apply(SphereFold).
void sphere_fold(inout vec3 p, inout float dr, vec4 d0, vec4 d1, vec4 d2) {
  float r2 = dot(p, p);
  float k = 1.0;
  if (r2 < d0.x) {
    k = d0.y / d0.x;  // linear inner scaling
  } else if (r2 < d0.y) {
    k = d0.y / r2;    // sphere inversion
  }
  p *= k;
  dr *= k;
}
