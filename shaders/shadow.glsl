// Soft shadows: from a hit, lifted off the surface by its hit threshold, sphere-trace towards
// the light; occluded (0) where the DE falls below the threshold, else the penumbra
// min over the steps of h / (t tan(softness / 2)) (Quilez), 1 lit; a surface facing away is
// in its own shadow. The ray ends at the light (max_distance for a directional one) or where
// it leaves the fractal's bounding sphere. CPU twin: engine/fractal/soft_shadow.cpp.
// Up to four hits' rays towards one light march together, their DEs in independent
// dependency chains (distanceEstimatePair / Quad), each ray exactly as the twin marches it.
// Needs distance.glsl, the frame block and hit.glsl.

struct ShadowRays {
  mat4x3 origin;  // column k: ray k's origin
  mat4x3 toLight;
  vec4 t;
  vec4 end;
  vec4 threshold;
  vec4 s;      // the penumbra so far
  vec4 going;  // 1 while the ray marches, else 0
};

// Ray `lane` of `rays` from hit h (unit normal n) towards light k (FrameUniforms::lights).
void startShadowRay(inout ShadowRays rays, int lane, Hit h, vec3 n, int k) {
  vec4 where = perPixel.lights[2 * k];
  float threshold = h.surface.x * perPixel.march.x;
  vec3 origin = h.position + n * threshold;
  vec3 toLight = -where.xyz;
  float end = perPixel.march.y;
  if (where.w != 0.0) {  // a point light
    vec3 d = where.xyz - origin;
    end = length(d);
    toLight = end > 0.0 ? d / end : n;
  }
  bool facesLight = dot(n, toLight) > 0.0;
  float radius = perPixel.cameraPosition.w;
  if (radius > 0.0) {
    float b = dot(origin, toLight);
    float disc = b * b - (dot(origin, origin) - radius * radius);
    end = disc < 0.0 ? 0.0 : min(end, -b + sqrt(disc));
  }
  rays.origin[lane] = origin;
  rays.toLight[lane] = toLight;
  rays.t[lane] = 0.0;
  rays.end[lane] = end;
  rays.threshold[lane] = threshold;
  rays.s[lane] = facesLight ? 1.0 : 0.0;
  rays.going[lane] = facesLight && 0.0 < end ? 1.0 : 0.0;
}

// A ray that takes no step (a pair's unused lanes).
void idleShadowRay(inout ShadowRays rays, int lane) {
  rays.origin[lane] = rays.toLight[lane] = vec3(0.0);
  rays.t[lane] = rays.end[lane] = rays.threshold[lane] = 0.0;
  rays.s[lane] = 1.0;
  rays.going[lane] = 0.0;
}

vec3 shadowPoint(ShadowRays rays, int lane) { return rays.origin[lane] + rays.t[lane] * rays.toLight[lane]; }

// One step of every ray still going, with the DEs `h` at their points. Selections (mix with a
// bvec4), not blends: the penumbra is h / 0 at t = 0, and 0 times that is no 0.
void advanceShadowRays(inout ShadowRays rays, vec4 h, float tanHalfSoftness) {
  vec4 blocked = rays.going * vec4(lessThan(h, rays.threshold));
  vec4 open = rays.going - blocked;
  rays.s = mix(rays.s, vec4(0.0), greaterThan(blocked, vec4(0.0)));
  if (tanHalfSoftness > 0.0)
    rays.s = mix(rays.s, min(rays.s, h / (rays.t * tanHalfSoftness)), greaterThan(open * rays.t, vec4(0.0)));
  rays.t += open * h;
  rays.going = open * vec4(lessThan(rays.t, rays.end));
}

// The rays of lanes 0 and 1 (the others idle) marched to their ends; their s, clamped.
vec2 marchShadowPair(ShadowRays rays, float tanHalfSoftness) {
  for (int step = 0; step < u.sizes.z && rays.going.x + rays.going.y > 0.0; ++step) {
    vec2 h = distanceEstimatePair(shadowPoint(rays, 0), shadowPoint(rays, 1));
    advanceShadowRays(rays, vec4(h, 0.0, 0.0), tanHalfSoftness);
  }
  return clamp(rays.s.xy, 0.0, 1.0);
}

// All four.
vec4 marchShadowQuad(ShadowRays rays, float tanHalfSoftness) {
  for (int step = 0; step < u.sizes.z && dot(rays.going, vec4(1.0)) > 0.0; ++step) {
    vec4 h = distanceEstimateQuad(shadowPoint(rays, 0), shadowPoint(rays, 1), shadowPoint(rays, 2),
                                  shadowPoint(rays, 3));
    advanceShadowRays(rays, h, tanHalfSoftness);
  }
  return clamp(rays.s, 0.0, 1.0);
}
