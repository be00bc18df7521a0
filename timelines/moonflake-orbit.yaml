# Moonflake orbit: the camera circles the Moonflake once while the light sweeps round the
# other way, so its relief catches the light from every side in turn. Both loop seamlessly (the last
# key repeats the first; `extrapolate: loop` wraps the neighbours), so the clip can repeat.
version: 1
output: {resolution: [1280, 720], fps: 30, duration: 6s}
render: {max_steps: 200, max_distance: auto, detail: 1.0}
fractal:
  iterations: 25
  scale: 2.5
  offset: [-2, -1, 0]
  operators:
    - plane_fold: {normal: [0.71, -0.71, 0]}
    - plane_fold: {normal: [0.71, 0, -0.71]}
    - plane_fold: {normal: [0, 0.71, -0.71]}
    - sphere_fold: {min_radius2: 0.25, fixed_radius2: 1.0}
camera:
  # Eight keys 45 degrees apart on a cone round the axis the seed looks along (35 degrees off
  # it), so the camera always faces the flake and sees its relief from every side.
  position:
    extrapolate: loop
    keys:
      - {time: 0s, value: [2.954, 0.426, 1.789]}
      - {time: 0.75s, value: [3.201, 1.129, 0.948]}
      - {time: 1.5s, value: [2.806, 2.121, 0.600]}
      - {time: 2.25s, value: [2.000, 2.821, 0.948]}
      - {time: 3s, value: [1.255, 2.820, 1.789]}
      - {time: 3.75s, value: [1.008, 2.117, 2.629]}
      - {time: 4.5s, value: [1.403, 1.125, 2.978]}
      - {time: 5.25s, value: [2.209, 0.425, 2.629]}
      - {time: 6s, value: [2.954, 0.426, 1.789]}
  look_at: [0.72, 0.64, 0.56]
  up: [0, 0, 1]
  fov: 46
lights:
  # The key light's direction turns on the sphere (catmull_rom: a smooth spherical spline), a
  # quarter turn every 1.5 s, 40 degrees below the horizon; its shadows sweep round the relief.
  - direction:
      interpolation: catmull_rom
      extrapolate: loop
      keys:
        - {time: 0s, value: [-0.542, -0.542, -0.643]}
        - {time: 1.5s, value: [-0.542, 0.542, -0.643]}
        - {time: 3s, value: [0.542, 0.542, -0.643]}
        - {time: 4.5s, value: [0.542, -0.542, -0.643]}
        - {time: 6s, value: [-0.542, -0.542, -0.643]}
  # A dim, cool fill light straight down the flake's axis, without shadows, so the side
  # turned away from the key light keeps its relief.
  - {direction: [0, 0, -1], color: [0.8, 0.85, 1], intensity: 0.4, shadows: false}
coloring: {mode: orbit_trap}
