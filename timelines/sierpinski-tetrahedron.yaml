# The Sierpinski tetrahedron: three folds through the planes x + y = 0, x + z = 0 and
# y + z = 0, then scale 2 about the corner (1, 1, 1). (The seed's Devils Hedron is this with a
# sphere fold added.) Idea for an animation: a rotation about [1, 1, 1] keyed from 0 to 120
# degrees, which the tetrahedron's symmetry turns into a loop.
version: 1
output: {resolution: [1280, 720], fps: 30, frames: 1}
render: {max_steps: 300, max_distance: auto, detail: 1.0}
fractal:
  iterations: 14
  scale: 2
  offset: [-1, -1, -1]
  operators:
    - plane_fold: {normal: [1, 1, 0]}
    - plane_fold: {normal: [1, 0, 1]}
    - plane_fold: {normal: [0, 1, 1]}
camera: {position: [-2.2, 1.4, -1.9], look_at: [0.1, 0, 0.1], fov: 45}
light: {direction: [0.4, -1, 0.6]}
coloring: {mode: origin_trap, palette_frequency: 1.5}
