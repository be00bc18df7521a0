version: 1
output: {resolution: [64, 36], fps: 24, duration: 1s}
fractal:
  iterations: 8
  operators:
    - rotation: {axis: [0, 0, 1], angle: 30, iterations: [5, 2]}
camera: {position: [0, 0, 3.2], fov: 60}
