# The Mandelbox (Tom Lowe's): a box fold and a sphere fold, scale 2, with the point being
# estimated as the offset (its Mandelbrot form). Mandelbulber2's "mandelbox" formula.
# Scale -1.5 gives the other classic, about a third the size (try --set fractal.scale=-1.5
# --set camera.position=[3,2.5,5]). Idea for an animation: key the scale from 2 to 2.3 and watch the towers grow.
version: 1
output: {resolution: [1280, 720], fps: 30, frames: 1}
render: {max_steps: 300, max_distance: auto, detail: 1.0}
fractal:
  iterations: 14
  scale: 2
  offset: position
  operators:
    - box_fold: {limit: 1}
    - sphere_fold: {min_radius2: 0.25, fixed_radius2: 1}
camera: {position: [11, 8, 16], look_at: [0, 0, 0], fov: 45}
light: {direction: [-0.5, -1, -0.7]}
coloring: {mode: origin_trap, palette_frequency: 0.3}
