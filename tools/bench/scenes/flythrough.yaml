# Benchmark scene (tools/bench/run): timelines/devils-hedron-flythrough.yaml as 24 frames at 320x180
# (3 fps over its 8 s), HBAO on: the animation figures (end-to-end time vs pure render time).
# The seed's look but for the shadows stated (docs/shading.md, "Defaults"), pinned so that the figures
# stay comparable with those measured before the defaults changed.
version: 1
output: {resolution: [320, 180], fps: 3, duration: 8s}
render: {max_steps: 200, max_distance: auto, detail: 1.0, over_relaxation: 1.2, samples: 1}
fractal:
  iterations: 25
  scale: 2
  offset: [-1, -1, -1]
  operators:
    - plane_fold: {normal: [0.71, 0.71, 0]}
    - plane_fold: {normal: [0.71, 0, 0.71]}
    - plane_fold: {normal: [0, 0.71, 0.71]}
    - sphere_fold: {min_radius2: 0.25, fixed_radius2: 1.0}
camera:
  # catmull_rom (centripetal for positions) is the default: no corners at the keys. At a
  # constant speed along the path the camera does not rush the swing and crawl down the tunnel.
  path: {speed: constant, ease: in_out_sine}
  position:
    keys:
      - {time: 0s, value: [-1.32, -2.15, 1.15]}   # the seed's view
      - {time: 2s, value: [-2.2, -1.7, -0.4]}
      - {time: 4s, value: [-1.4, -1.4, -1.4]}     # on the tunnel's axis, (-1, -1, -1)
      - {time: 6s, value: [-0.5, -0.5, -0.5]}
      - {time: 8s, value: [-0.05, -0.05, -0.05]}  # the hollow at the centre
  look_at:
    keys:
      - {time: 0s, value: [0, 0, 0]}
      - {time: 4s, value: [0, 0, 0]}
      - {time: 8s, value: [0.6, 0.6, 0.6]}
  up: [0, 0, 1]
  fov: {keys: [{time: 0s, value: 56}, {time: 5s, value: 56}, {time: 8s, value: 70}], interpolation: smooth}
light: {direction: [-1, 1, -1], shadows: {enabled: false}}
coloring: {mode: orbit_trap}
ao: {enabled: true, mode: hbao, radius: 0.1, strength: 1}
sky: {enabled: false}
shading: {ambient: 0.2, specular: 0, shininess: 4}
