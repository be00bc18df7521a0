// Primary rays: cameraRay is the one place a pixel's ray is made. CPU twin:
// engine/scene/camera.cpp primaryRay(). Film points are in pixel units with (0.5, 0.5) the
// centre of the top-left pixel; y points down.

// The pinhole's ray through a film point, scaled so that its component along the view axis is
// 1: a point at camera-space depth z lies at cameraPosition + z * viewRay(point). With a thin
// lens, each sample's pinhole sits at its point of the lens and its rays are sheared to meet
// the centre's at the focus plane (lensShear; scene::throughLens): every ray of a sample still
// leaves one origin, so the cone pass and the march's shared origin hold unchanged.
vec3 viewRay(vec2 filmPoint) {
  vec2 size = vec2(u.sizes.xy);
  float sx = filmPoint.x / size.x * 2.0 - 1.0;
  float sy = 1.0 - filmPoint.y / size.y * 2.0;
  float tanHalfFov = perPixel.cameraForward.w;
  float aspect = perPixel.cameraRight.w;
  return perPixel.cameraForward.xyz + sx * tanHalfFov * aspect * perPixel.cameraRight.xyz +
         sy * tanHalfFov * perPixel.cameraUp.xyz + perPixel.lensShear.xyz;
}

// The pinhole's unit direction through a film point. Only the cone pass (march_cone.comp)
// asks for it directly: it bounds a block's rays by one cone from the camera's position.
vec3 pinholeDirection(vec2 filmPoint) { return normalize(viewRay(filmPoint)); }

// A primary ray: where it starts, its unit direction, and that direction scaled to a
// view-axis component of 1 (so origin + depth * perDepth lies at camera-space depth `depth`).
struct CameraRay {
  vec3 origin;
  vec3 dir;
  vec3 perDepth;
};

// The ray of `pixel` for the anti-aliasing sample `aaSample` (PassPush.jitter: xy its position
// inside the pixel, z its index, w the count). Every pass that marches a pixel's ray or
// rebuilds its hit point from the G-buffer (the march, the surface pass, HBAO, shade) asks
// here, so each rebuilds the point the march found, bit for bit.
CameraRay cameraRay(ivec2 pixel, vec4 aaSample) {
  CameraRay r;
  r.origin = perPixel.cameraPosition.xyz;
  r.perDepth = viewRay(vec2(pixel) + aaSample.xy);
  r.dir = normalize(r.perDepth);
  return r;
}

// The ray's point at distance t (gSurface.x), and at camera-space depth (gSurface.y).
vec3 pointAt(CameraRay r, float t) { return r.origin + t * r.dir; }
vec3 pointAtDepth(CameraRay r, float depth) { return r.origin + depth * r.perDepth; }
