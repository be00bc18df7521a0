// Translate: p += d0.xyz. CPU twin: engine/fractal/operators/translate.cpp apply.
void translate(inout vec3 p, inout float dr, vec4 d0, vec4 d1, vec4 d2) { p += d0.xyz; }
