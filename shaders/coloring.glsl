// Surface colour from the trap values the march stored (gTrap): the seed's orbit-trap blend,
// a solid colour, or a classic trap's distance through the cosine palette.
// Needs the uniform block `u` and palette.glsl.

vec3 albedoFromTrap(vec3 trap) {
  int mode = u.flags.y;
  if (mode == FRAC_COLORING_SOLID) return u.albedo.rgb;
  if (mode == FRAC_COLORING_ORBIT_TRAP)
    return trap.x * u.trapColors[0].rgb + trap.y * u.trapColors[1].rgb + trap.z * u.trapColors[2].rgb;
  float t = trap.x * u.paletteA.w + u.paletteB.w;
  return paletteColor(u.paletteA.xyz, u.paletteB.xyz, u.paletteC.xyz, u.paletteD.xyz, t);
}
