# Benchmark scene (tools/bench/run): the seed's Devils Hedron, 12 iterations, in the same view as
# ../shared/bench/devils-axis.fract (Mandelbulber2 2.20); HBAO on. Matched: its .fract is generated
# by tools/bench/fract-from-timeline. Shapes coincide; edge thickness differs (stop thresholds differ).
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
light: {direction: [-1, -1, -1], shadows: {enabled: false}}
ao: {enabled: true, mode: hbao, radius: 0.1, strength: 1}
sky: {enabled: false}
shading: {ambient: 0.2, specular: 0, shininess: 4}
