# Moonflake, six random variants: the offset drawn along a segment (one vector axis) and the
# light from one of three directions. The seed fixes the draw: the same six on every machine.
timeline: ../moonflake.yaml
time: 0s
mode: random
count: 6
seed: 2026
axes:
  - {param: fractal.offset, range: {from: [-2.2, -1.1, 0], to: [-1.8, -0.9, 0]}}
  - {param: light.direction, values: [[-1, -1, -1], [1, -1, -1], [-1, 1, -1]]}
output: {resolution: [320, 180]}
