# The Devils Hedron with a classic point trap through a cosine palette, DE ambient occlusion,
# 4x anti-aliasing, a gradient background and distance fog (docs/shading.md).
version: 1
output: {resolution: [1280, 720], fps: 30, frames: 1}
render: {samples: 4}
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
coloring: {mode: point_trap, point: [0.5, 0.5, 0.5], palette_frequency: 1.5}
ao: {mode: de, radius: 0.15}
background: {top: [0.25, 0.3, 0.4], bottom: [0.02, 0.02, 0.03]}
fog: {enabled: true, density: 0.15}
