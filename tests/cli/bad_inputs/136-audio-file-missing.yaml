version: 1
output: {resolution: [64, 36], fps: 24, duration: 1s}
audio: {file: no-such-song.flac}
fractal:
  operators:
    - plane_fold: {normal: [0.71, 0.71, 0]}
camera: {position: [0, 0, 3.2], fov: 60}
