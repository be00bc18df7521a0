version: 1
output: {resolution: [64, 36], fps: 24, duration: 1s}
fractal:
  iterations: 8
  operators:
    - plane_fold: {normal: [0.71, 0.71, 0]}
camera:
  position: {keys: [{time: 0s, value: [0, 0, 3]}, {time: 1s, value: [0, 0, -3]}]}
