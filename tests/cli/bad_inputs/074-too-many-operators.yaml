version: 1
output: {resolution: [64, 36], fps: 24, duration: 1s}
fractal:
  operators:
    - box_fold: {}
    - box_fold: {}
    - box_fold: {}
    - box_fold: {}
    - box_fold: {}
    - box_fold: {}
    - box_fold: {}
    - box_fold: {}
    - box_fold: {}
    - box_fold: {}
    - box_fold: {}
    - box_fold: {}
    - box_fold: {}
    - box_fold: {}
    - box_fold: {}
    - box_fold: {}
    - box_fold: {}
    - box_fold: {}
    - box_fold: {}
    - box_fold: {}
    - box_fold: {}
    - box_fold: {}
    - box_fold: {}
    - box_fold: {}
    - box_fold: {}
    - box_fold: {}
    - box_fold: {}
    - box_fold: {}
    - box_fold: {}
    - box_fold: {}
    - box_fold: {}
    - box_fold: {}
    - box_fold: {}
camera: {position: [0, 0, 3.2], fov: 60}
