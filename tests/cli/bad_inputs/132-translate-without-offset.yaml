version: 1
output: {resolution: [64, 36], fps: 24, duration: 1s}
fractal:
  iterations: 8
  operators:
    - translate: {}
camera: {position: [0, 0, 3.2], fov: 60}
