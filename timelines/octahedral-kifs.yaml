# The octahedral KIFS (Knighty's): fold into the positive octant, sort the coordinates, scale 2
# about the vertex (1, 0, 0); a twist each iteration makes it crystalline. Idea for an
# animation: key the rotation's angle from 0 to 30 degrees.
version: 1
output: {resolution: [1280, 720], fps: 30, frames: 1}
render: {max_steps: 300, max_distance: auto, detail: 1.0}
fractal:
  iterations: 12
  scale: 2
  offset: [-1, 0, 0]
  operators:
    - plane_fold: {normal: [1, 0, 0]}
    - plane_fold: {normal: [0, 1, 0]}
    - plane_fold: {normal: [0, 0, 1]}
    - plane_fold: {normal: [1, -1, 0]}
    - plane_fold: {normal: [1, 0, -1]}
    - plane_fold: {normal: [0, 1, -1]}
    - rotation: {axis: [1, 1, 0], angle: 12}
camera: {position: [1.35, 1.1, 1.95], look_at: [0, 0, 0], fov: 45}
light: {direction: [-0.7, -1, -0.4]}
coloring: {mode: orbit_trap}
