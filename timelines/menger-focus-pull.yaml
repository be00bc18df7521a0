# A focus pull across the Menger sponge: a thin lens (camera.aperture, world units) whose focus
# moves from the near corner to the far corner in view over three seconds, then holds.
# 16 samples give the lens 16 points, so out-of-focus detail blurs smoothly (docs/camera.md).
#   fracaleido render timelines/menger-focus-pull.yaml -o focus.mp4
version: 1
output: {resolution: [1280, 720], fps: 24, duration: 4s}
render: {max_steps: 300, max_distance: auto, samples: 16}
fractal:
  iterations: 8
  scale: 3
  offset: [-2, -2, -2]
  operators:
    - plane_fold: {normal: [1, 0, 0]}
    - plane_fold: {normal: [0, 1, 0]}
    - plane_fold: {normal: [0, 0, 1]}
    - plane_fold: {normal: [1, -1, 0]}
    - plane_fold: {normal: [1, 0, -1]}
    - plane_fold: {normal: [0, 1, -1]}
    - plane_fold: {normal: [0, 0, 1], distance: 0.3333333}
camera:
  position: [1.9, 1.1, 2.4]
  look_at: [-0.1, -0.2, 0]
  fov: 45
  aperture: 0.05
  # The depth of the plane in focus: the near corner (1, 1, 1) lies 1.56 along the view,
  # the far corner in view, (-1, 1, -1), 4.16.
  focus_distance:
    keys:
      - {time: 0s, value: 1.6, ease: in_out_sine}
      - {time: 3s, value: 4.2}
light: {direction: [-0.6, -1, -0.5]}
coloring: {mode: solid, color: [0.9, 0.84, 0.74]}
