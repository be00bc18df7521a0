// Surface colour from the trap values the march stored (gTrap): the seed's orbit-trap blend,
// a solid colour, or a classic trap's distance through the cosine palette.
// Needs the uniform block `u`, the storage view `perPixel` and palette.glsl.

// The gradient's colour at t (`coloring.gradient`; perPixel.paletteC.w stops in gradientStops,
// rgb linear, w the position). CPU twin: engine/fractal/palette.cpp gradientColor().
vec3 gradientColor(float t) {
  int count = int(perPixel.paletteC.w);
  vec4 previous = perPixel.gradientStops[0];
  if (t <= previous.w) return previous.rgb;
  for (int k = 1; k < count; ++k) {
    vec4 next = perPixel.gradientStops[k];
    if (t <= next.w) return mix(previous.rgb, next.rgb, (t - previous.w) / (next.w - previous.w));
    previous = next;
  }
  return previous.rgb;
}

// With a gradient (`coloring.gradient`, perPixel.paletteC.w stops), the orbit trap's dominant
// weight (fractal::orbitTrapGradientPosition) or a classic trap's palette argument, repeating
// every unit, goes through it instead of the colours or the cosine palette.
vec3 albedoFromTrap(vec3 trap) {
  int mode = u.flags.y;
  bool gradient = perPixel.paletteC.w > 0.0;
  if (mode == FRAC_COLORING_SOLID) return perPixel.albedo.rgb;
  if (mode == FRAC_COLORING_ORBIT_TRAP) {
    if (gradient) return gradientColor(clamp((max(trap.x, max(trap.y, trap.z)) - 0.57735027) / (1.0 - 0.57735027), 0.0, 1.0));
    return trap.x * perPixel.trapColors[0].rgb + trap.y * perPixel.trapColors[1].rgb + trap.z * perPixel.trapColors[2].rgb;
  }
  float t = trap.x * perPixel.paletteA.w + perPixel.paletteB.w;
  if (gradient) return gradientColor(t - floor(t));
  return paletteColor(perPixel.paletteA.xyz, perPixel.paletteB.xyz, perPixel.paletteC.xyz, perPixel.paletteD.xyz, t);
}
