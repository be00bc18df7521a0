// Box fold: p = clamp(p, -limit, limit) * 2 - p, limit in d0.x.
// CPU twin: engine/fractal/operators/box_fold.cpp apply.
void box_fold(inout vec3 p, inout float dr, vec4 d0, vec4 d1, vec4 d2) {
  p = clamp(p, vec3(-d0.x), vec3(d0.x)) * 2.0 - p;
}
