// Surface colour from the trap values the march stored (gTrap): the seed's orbit-trap blend,
// a solid colour, or a classic trap's distance through the cosine palette.
// Needs the uniform block `u` and palette.glsl.

vec3 albedoFromTrap(vec3 trap) {
  int mode = u.flags.y;
  if (mode == FRAC_COLORING_SOLID) return perPixel.albedo.rgb;
  if (mode == FRAC_COLORING_ORBIT_TRAP)
    return trap.x * perPixel.trapColors[0].rgb + trap.y * perPixel.trapColors[1].rgb + trap.z * perPixel.trapColors[2].rgb;
  float t = trap.x * perPixel.paletteA.w + perPixel.paletteB.w;
  return paletteColor(perPixel.paletteA.xyz, perPixel.paletteB.xyz, perPixel.paletteC.xyz, perPixel.paletteD.xyz, t);
}
