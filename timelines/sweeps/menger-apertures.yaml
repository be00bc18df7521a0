# The focus pull's Menger sponge at four lens radii, focused on its near corner: a contact sheet
# of how much depth of field each aperture gives (docs/camera.md).
#   fracaleido sweep timelines/sweeps/menger-apertures.yaml -o out/apertures
timeline: ../menger-focus-pull.yaml
time: 0s
axes:
  - {param: camera.aperture, values: [0, 0.02, 0.05, 0.1]}
output: {resolution: [320, 180], samples: 16}
