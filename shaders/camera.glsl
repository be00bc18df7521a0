// Primary rays. CPU twin: engine/scene/camera.cpp primaryRay().
// pixel is in pixel units with (0.5, 0.5) the centre of the top-left pixel; y points down.
vec3 primaryRay(vec2 pixel) {
  vec2 size = vec2(u.sizes.xy);
  float sx = pixel.x / size.x * 2.0 - 1.0;
  float sy = 1.0 - pixel.y / size.y * 2.0;
  float tanHalfFov = u.cameraForward.w;
  float aspect = u.cameraRight.w;
  return normalize(u.cameraForward.xyz + sx * tanHalfFov * aspect * u.cameraRight.xyz +
                   sy * tanHalfFov * u.cameraUp.xyz);
}
