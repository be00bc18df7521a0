version: 1
output: {resolution: [64, 36], fps: 24, duration: 1s}
fractal:
  scale: {value: 2, gain: 3}
  operators:
    - plane_fold: {normal: [0.71, 0.71, 0]}
camera: {position: [0, 0, 3.2], fov: 60}
