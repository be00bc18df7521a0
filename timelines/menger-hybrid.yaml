# A hybrid (Mandelbulber2's hybrid slots): the Menger sponge whose first two iterations are
# twisted about z, so its large blocks turn and its fine detail stays the sponge's. Idea for an
# animation: key the twist's angle from 0 to 45 degrees.
version: 1
output: {resolution: [1280, 720], fps: 30, frames: 1}
render: {max_steps: 300, max_distance: auto, detail: 1.0}
fractal:
  iterations: 8
  scale: 3
  offset: [-2, -2, -2]
  operators:
    - rotation: {axis: [0, 0, 1], angle: 25, iterations: [0, 1]}
    - plane_fold: {normal: [1, 0, 0]}
    - plane_fold: {normal: [0, 1, 0]}
    - plane_fold: {normal: [0, 0, 1]}
    - plane_fold: {normal: [1, -1, 0]}
    - plane_fold: {normal: [1, 0, -1]}
    - plane_fold: {normal: [0, 1, -1]}
    - plane_fold: {normal: [0, 0, 1], distance: 0.3333333}
camera: {position: [2.6, 1.9, 3.2], look_at: [0, 0, 0], fov: 40}
light: {direction: [-0.6, -1, -0.5]}
coloring: {mode: origin_trap, palette_frequency: 0.4}
