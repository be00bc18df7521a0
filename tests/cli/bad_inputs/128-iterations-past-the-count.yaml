version: 1
output: {resolution: [64, 36], fps: 24, duration: 1s}
fractal:
  operators:
    - box_fold: {}
    - translate: {offset: [0.5, 0, 0], iterations: [12, 20]}
  iterations: 10
camera: {position: [0, 0, 3.2], fov: 60}
