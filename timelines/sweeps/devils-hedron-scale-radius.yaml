# Devils Hedron's scale against its sphere fold's inner radius: 3 x 3 stills and a contact
# sheet to choose from.  fracaleido sweep timelines/sweeps/devils-hedron-scale-radius.yaml -o out/
timeline: ../devils-hedron.yaml      # relative to this file
time: 0s
mode: product                        # the last axis varies fastest
axes:
  - {param: fractal.scale, values: [1.8, 2.0, 2.2]}
  - {param: "fractal.operators[3].sphere_fold.min_radius2", range: {from: 0.1, to: 0.4, steps: 3}}
output: {resolution: [320, 180]}
