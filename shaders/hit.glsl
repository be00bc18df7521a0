// A hit of this sample as the passes after the march see it (the surface pass, shade): its
// pixel, its gSurface texel (gbuffer.glsl), the camera ray the march took and the point it
// found on it. The G-buffer keeps the ray's t; the point is rebuilt with the march's own ray
// (camera.glsl cameraRay), so it is the march's bit for bit. Needs gSurface and push.
struct Hit {
  ivec2 pixel;
  vec4 surface;
  CameraRay ray;
  vec3 position;
};

Hit hitAt(ivec2 pixel, vec4 surface) {
  Hit h;
  h.pixel = pixel;
  h.surface = surface;
  h.ray = cameraRay(pixel, push.jitter);
  h.position = pointAt(h.ray, surface.x);
  return h;
}
