// Rotation: p = R p with R's columns in d0, d1, d2 (built on the CPU by fractal::rotationMatrix).
// CPU twin: engine/fractal/operators.cpp apply(Rotation).
void rotation(inout vec3 p, inout float dr, vec4 d0, vec4 d1, vec4 d2) {
  p = mat3(d0.xyz, d1.xyz, d2.xyz) * p;
}
