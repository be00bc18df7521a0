# Benchmark scene (tools/bench/run): devils-axis.yaml (the seed's Devils Hedron, 12 iterations,
# the view of ../shared/bench/devils-axis.fract; HBAO on) with soft shadows from its one light,
# 2 degrees wide, set here whatever the default. Matched: tools/bench/fract-from-timeline turns
# Mandelbulber2's shadows on (shadows_cone_angle 1, half our softness; penetrating_lights false).
# The light comes from behind the fractal: its shadows show on the small pyramid in the middle
# and along the ridge.
# The seed's look but for the shadows stated (docs/shading.md, "Defaults"), pinned so that the figures
# stay comparable with those measured before the defaults changed.
version: 1
output: {resolution: [1280, 720], fps: 24, frames: 1}
render: {max_steps: 256, max_distance: 20, detail: 1.0, over_relaxation: 1.2, samples: 1}
fractal:
  iterations: 12
  scale: 2
  offset: [-1, -1, -1]
  operators:
    - plane_fold: {normal: [0.71, 0.71, 0]}
    - plane_fold: {normal: [0.71, 0, 0.71]}
    - plane_fold: {normal: [0, 0.71, 0.71]}
    - sphere_fold: {min_radius2: 0.25, fixed_radius2: 1.0}
camera: {position: [0.3, -3.2, 0.4], look_at: [0, 0, 0], up: [0, 0, 1], fov: 56}
light: {direction: [-1, -1, -1], shadows: {enabled: true, softness: 2}}
ao: {enabled: true, mode: hbao, radius: 0.1, strength: 1}
sky: {enabled: false}
shading: {ambient: 0.2, specular: 0, shininess: 4}
