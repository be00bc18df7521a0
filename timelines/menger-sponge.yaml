# The Menger sponge as a plain operator list: fold into the positive octant, sort the
# coordinates (x >= y >= z), fold z about the plane z = 1/3, then scale 3 about the corner
# (1, 1, 1). Mandelbulber2's "menger_sponge" formula, written out. Idea for an animation:
# fly in through a face's central hole (camera.position keyed towards [0, 0, 1.2]).
version: 1
output: {resolution: [1280, 720], fps: 30, frames: 1}
render: {max_steps: 300, max_distance: auto, detail: 1.0}
fractal:
  iterations: 8
  scale: 3
  offset: [-2, -2, -2]
  operators:
    - plane_fold: {normal: [1, 0, 0]}          # x = |x|
    - plane_fold: {normal: [0, 1, 0]}          # y = |y|
    - plane_fold: {normal: [0, 0, 1]}          # z = |z|
    - plane_fold: {normal: [1, -1, 0]}         # x >= y
    - plane_fold: {normal: [1, 0, -1]}         # x >= z
    - plane_fold: {normal: [0, 1, -1]}         # y >= z
    - plane_fold: {normal: [0, 0, 1], distance: 0.3333333}   # the middle slab's step
camera: {position: [2.0, 1.5, 2.6], look_at: [0, 0, 0], fov: 40}
light: {direction: [-0.6, -1, -0.5]}
coloring: {mode: solid, color: [0.9, 0.84, 0.74]}
