// Conventions shared by the passes that read the G-buffer.
//   gSurface: x ray distance t; y camera-space depth (+inf on a miss); z march steps; w the
//             sample's stamp (PassPush.modes.w) for a hit of this sample, minus the stamp for a
//             miss this sample wrote (the march's misses, the cone pass's steps shares); any
//             other w is an earlier sample's texel, which this one reads as a miss with no steps.
//             So no clear of gSurface at the start of a sample (on lavapipe one thread fills
//             the whole image): the renderer clears it once, then at each
//             sample's new stamp every texel of the sample before reads as not written.
//   gNormal:  xyz world-space unit normal
//   gTrap:    xyz orbit-trap weights (orbit_trap), or x the trap distance (classic traps)
//   (gNormal and gTrap are written only where gSurface.w says hit; read nowhere else)
//   AO image: x ao (1 = unoccluded); y depth as gSurface.y; zw the normal, octahedral-encoded,
//             so the blur finds everything its weights need in one texel

// (A function: GLSL does not take uintBitsToFloat as a constant initialiser.)
float infinity() { return uintBitsToFloat(0x7f800000u); }

// Whether a gSurface texel is a hit of the sample stamped `stamp` (PassPush.modes.w).
bool surfaceHit(vec4 surface, int stamp) { return surface.w == float(stamp); }
// Its steps: those this sample wrote, else none (an earlier sample's texel: a miss with no steps).
float surfaceSteps(vec4 surface, int stamp) { return abs(surface.w) == float(stamp) ? surface.z : 0.0; }

// Octahedral normal encoding (Meyer et al. 2010, "On floating-point normal vectors").
vec2 octWrap(vec2 v) { return (1.0 - abs(v.yx)) * vec2(v.x >= 0.0 ? 1.0 : -1.0, v.y >= 0.0 ? 1.0 : -1.0); }

vec2 octEncode(vec3 n) {
  n /= abs(n.x) + abs(n.y) + abs(n.z);
  return n.z >= 0.0 ? n.xy : octWrap(n.xy);
}

vec3 octDecode(vec2 e) {
  vec3 n = vec3(e, 1.0 - abs(e.x) - abs(e.y));
  if (n.z < 0.0) n.xy = octWrap(n.xy);
  return normalize(n);
}

