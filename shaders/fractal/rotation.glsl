// Rotation: p = R p with R's columns in d0, d1, d2 (built on the CPU by fractal::rotationMatrix).
// CPU twin: engine/fractal/operators/rotation.cpp apply.
void rotation(inout vec3 p, inout float dr, vec4 d0, vec4 d1, vec4 d2) {
  // `precise` forbids fusing the products into FMAs, so the GPU rounds exactly as the CPU
  // reference: inside the set rounding differences grow by |scale| every iteration.
  precise vec3 rotated = d0.xyz * p.x + d1.xyz * p.y + d2.xyz * p.z;
  p = rotated;
}
