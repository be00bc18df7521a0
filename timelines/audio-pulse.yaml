# Devils Hedron cut to a beat: the kick swells the scale, the hi-hats flick the fold's turn, and
# every beat flashes the light. The soundtrack is made by tools/make-example-audio; a
# video render carries it (docs/audio.md). Try: fracaleido audio timelines/audio-pulse.yaml -o env.png
version: 1
output: {resolution: [1280, 720], fps: 30, duration: 8s}
audio: {file: audio/pulse.flac}
fractal:
  iterations: 25
  # The kick's band (its sweep ends near 45 Hz): a quick rise, a quarter-second fall.
  scale: {value: 2, audio: {band: [30, 160], gain: 0.08, attack: 0.01s, release: 0.2s}}
  offset: [-1, -1, -1]
  operators:
    - plane_fold: {normal: [0.71, 0.71, 0]}
    - plane_fold: {normal: [0.71, 0, 0.71]}
    - plane_fold: {normal: [0, 0.71, 0.71]}
    - rotation:
        axis: [0, 0, 1]
        angle: {keys: [{time: 0s, value: 0}, {time: 8s, value: 24}], audio: {onset: [4000, 11025], gain: 4, release: 0.15s}}
    - sphere_fold: {min_radius2: 0.25, fixed_radius2: 1.0}
camera:
  position: {keys: [{time: 0s, value: [-1.32, -2.15, 1.15]}, {time: 8s, value: [-1.9, -1.5, 1.0]}]}
  look_at: [0, 0, 0]
  up: [0, 0, 1]
  fov: 56
light:
  direction: [-1, 1, -1]
  intensity: {value: 1, audio: {beat: 1, gain: 0.5, release: 0.25s}}
coloring: {mode: orbit_trap}
