# Benchmark scene (tools/bench/run): timelines/moonflake.yaml (25 iterations) with HBAO on. Matched:
# its stack (plane folds, then a sphere fold) maps onto Mandelbulber2's hybrid, see fract-from-timeline.
# The seed's look but for the shadows stated (docs/shading.md, "Defaults"), pinned so that the figures
# stay comparable with those measured before the defaults changed.
version: 1
output: {resolution: [1280, 720], fps: 30, frames: 1}
render: {max_steps: 200, max_distance: auto, detail: 1.0, over_relaxation: 1.2, samples: 1}
fractal:
  iterations: 25
  scale: 2.5
  offset: [-2, -1, 0]
  operators:
    - plane_fold: {normal: [0.71, -0.71, 0]}
    - plane_fold: {normal: [0.71, 0, -0.71]}
    - plane_fold: {normal: [0, 0.71, -0.71]}
    - sphere_fold: {min_radius2: 0.25, fixed_radius2: 1.0}
camera: {position: [2.41, 1.84, 2.06], look_at: [0.72, 0.64, 0.56], up: [0, 0, 1], fov: 46}
light: {direction: [-1, -1, -1], shadows: {enabled: false}}
coloring: {mode: orbit_trap}
ao: {enabled: true, mode: hbao, radius: 0.1, strength: 1}
sky: {enabled: false}
shading: {ambient: 0.2, specular: 0, shininess: 4}
