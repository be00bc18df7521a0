# Benchmark scene (tools/bench/camera): the seed's Devils Hedron under a slow camera move, the
# case where a sample pattern that changed from frame to frame would show as flicker: the camera
# moves along a chord of 6 degrees round the fractal over 24 frames (a quarter of a degree a frame).
version: 1
output: {resolution: [320, 180], fps: 24, frames: 24}
render: {max_steps: 200, max_distance: auto, detail: 1.0}
fractal:
  iterations: 12
  scale: 2
  offset: [-1, -1, -1]
  operators:
    - plane_fold: {normal: [0.71, 0.71, 0]}
    - plane_fold: {normal: [0.71, 0, 0.71]}
    - plane_fold: {normal: [0, 0.71, 0.71]}
    - sphere_fold: {min_radius2: 0.25, fixed_radius2: 1.0}
camera:
  position:
    interpolation: linear
    keys:
      - {frame: 0, value: [-1.32, -2.15, 1.15]}
      - {frame: 23, value: [-1.54, -2.0, 1.15]}
  look_at: [0, 0, 0]
  up: [0, 0, 1]
  fov: 56
