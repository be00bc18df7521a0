version: 1
output: {duration: -1s}
fractal:
  iterations: 8
  operators:
    - plane_fold: {normal: [0.71, 0.71, 0]}
    - sphere_fold: {min_radius2: 0.25, fixed_radius2: 1.0}
camera: {position: [0, 0, 3.2], fov: 60}
