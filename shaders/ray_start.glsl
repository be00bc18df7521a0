// Where a pixel's ray starts marching, shared by the march (march.comp) and the cone pass,
// which gives the pixels it keeps off the march (block_list.glsl) the steps share that the
// march would have given them. Only the
// stretch of the ray inside the fractal's bounding sphere (fractal::boundingRadius: no hit
// outside it) is marched, from where the ray enters or where its block's cone handed over
// (march_cone.comp), whichever is later; a ray that misses the sphere is sky at once, with no
// steps.
struct RayStart {
  float t;
  float end;        // where the march gives up: max_distance, or where it leaves the bounding sphere
  int budget;       // the steps it may take: max_steps less those of its block's cone
  float coneShare;  // its share of the cone's evaluations (the steps AOV counts them)
  bool done;        // no step to take
};

// `cone`: the block's texel of the cone image (x where its rays may start, y the cone's DE
// evaluations); `blockPixels`: how many of the frame's pixels the block has.
RayStart rayStart(vec3 origin, vec3 dir, float maxDistance, vec2 cone, int blockPixels) {
  RayStart s;
  s.t = 0.0;
  s.end = maxDistance;
  bool inside = true;
  float radius = perPixel.cameraPosition.w;
  if (radius > 0.0) {
    float b = dot(origin, dir);
    float disc = b * b - (dot(origin, origin) - radius * radius);
    float root = sqrt(max(disc, 0.0));
    inside = disc >= 0.0 && -b + root >= 0.0;
    s.t = max(0.0, -b - root);
    s.end = min(s.end, -b + root);
  }
  s.t = max(s.t, cone.x);
  s.budget = u.sizes.z - int(cone.y);
  s.coneShare = inside ? cone.y / float(blockPixels) : 0.0;
  s.done = !inside || s.t >= s.end || s.budget <= 0;
  return s;
}

// The pixels of `block` (in cone blocks of the frame) that the frame has.
int framePixelsOfBlock(ivec2 block) {
  ivec2 sides = min(ivec2(FRAC_CONE_BLOCK), u.sizes.xy - block * FRAC_CONE_BLOCK);
  return sides.x * sides.y;
}
