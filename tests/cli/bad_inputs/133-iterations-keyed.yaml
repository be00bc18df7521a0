version: 1
output: {resolution: [64, 36], fps: 24, duration: 1s}
fractal:
  iterations: 8
  operators:
    - box_fold: {iterations: {keys: [{time: 0s, value: [0, 2]}, {time: 1s, value: [0, 5]}]}}
camera: {position: [0, 0, 3.2], fov: 60}
