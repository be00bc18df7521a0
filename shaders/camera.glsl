// Primary rays. CPU twin: engine/scene/camera.cpp primaryRay().
// pixel is in pixel units with (0.5, 0.5) the centre of the top-left pixel; y points down.

// The ray through `pixel`, scaled so that its component along the view axis is 1: a point
// at camera-space depth z lies at cameraPosition + z * viewRay(pixel).
vec3 viewRay(vec2 pixel) {
  vec2 size = vec2(u.sizes.xy);
  float sx = pixel.x / size.x * 2.0 - 1.0;
  float sy = 1.0 - pixel.y / size.y * 2.0;
  float tanHalfFov = perPixel.cameraForward.w;
  float aspect = perPixel.cameraRight.w;
  return perPixel.cameraForward.xyz + sx * tanHalfFov * aspect * perPixel.cameraRight.xyz + sy * tanHalfFov * perPixel.cameraUp.xyz;
}

vec3 primaryRay(vec2 pixel) { return normalize(viewRay(pixel)); }
