// Inigo Quilez's cosine palette in sRGB-encoded values, decoded to linear.
// CPU twin: engine/fractal/palette.cpp paletteColor().

float srgbToLinear(float encoded) {
  return encoded <= 0.04045 ? encoded / 12.92 : pow((encoded + 0.055) / 1.055, 2.4);
}

// a + b cos(2 pi (c t + d)) per channel, the argument reduced to [-pi, pi) where GPUs'
// cos is accurate; clamped to 0..1, then decoded.
vec3 paletteColor(vec3 a, vec3 b, vec3 c, vec3 d, float t) {
  vec3 x = c * t + d + 0.5;
  vec3 reduced = x - floor(x) - 0.5;
  vec3 encoded = clamp(a + b * cos(6.28318530718 * reduced), 0.0, 1.0);
  return vec3(srgbToLinear(encoded.r), srgbToLinear(encoded.g), srgbToLinear(encoded.b));
}
