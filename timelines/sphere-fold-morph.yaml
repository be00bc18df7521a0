# Sphere-fold morph: the Devils Hedron from the seed's view while its sphere fold's radii
# breathe, from the seed's values through a swollen and a shrunken hedron and back. The radii
# are scale-like, so they are interpolated in log space; monotone never overshoots a key, which
# keeps min_radius2 below fixed_radius2 at every frame (the keys do, and each curve stays
# within its neighbouring keys).
version: 1
output: {resolution: [1280, 720], fps: 30, duration: 6s}
render: {max_steps: 200, max_distance: auto, detail: 1.0}
fractal:
  iterations: 25
  scale: 2
  offset: [-1, -1, -1]
  operators:
    - plane_fold: {normal: [0.71, 0.71, 0]}
    - plane_fold: {normal: [0.71, 0, 0.71]}
    - plane_fold: {normal: [0, 0.71, 0.71]}
    - sphere_fold:
        min_radius2:
          interpolation: monotone
          space: log
          extrapolate: loop
          keys:
            - {time: 0s, value: 0.25}
            - {time: 2s, value: 0.6, ease: in_out_sine}
            - {time: 4s, value: 0.05}
            - {time: 6s, value: 0.25}
        fixed_radius2:
          interpolation: monotone
          space: log
          extrapolate: loop
          keys:
            - {time: 0s, value: 1.0}
            - {time: 2s, value: 0.8, ease: in_out_sine}
            - {time: 4s, value: 1.4}
            - {time: 6s, value: 1.0}
camera: {position: [-1.32, -2.15, 1.15], look_at: [0, 0, 0], up: [0, 0, 1], fov: 56}
light: {direction: [-1, 1, -1]}
coloring: {mode: orbit_trap}
