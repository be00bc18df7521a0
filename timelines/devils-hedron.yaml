# Devils Hedron, from the seed: the Sierpinski tetrahedron with a sphere fold added. It holds
# a copy of itself in the middle, and the strings towards its edges are fractal too.
version: 1
output: {resolution: [1280, 720], fps: 30, frames: 1}
render: {max_steps: 200, max_distance: auto, detail: 1.0}
fractal:
  iterations: 25
  scale: 2
  offset: [-1, -1, -1]
  operators:
    - plane_fold: {normal: [0.71, 0.71, 0]}
    - plane_fold: {normal: [0.71, 0, 0.71]}
    - plane_fold: {normal: [0, 0.71, 0.71]}
    - sphere_fold: {min_radius2: 0.25, fixed_radius2: 1.0}
camera: {position: [-1.32, -2.15, 1.15], look_at: [0, 0, 0], up: [0, 0, 1], fov: 56}
light: {direction: [-1, 1, -1]}
coloring: {mode: orbit_trap}   # the seed's colouring
