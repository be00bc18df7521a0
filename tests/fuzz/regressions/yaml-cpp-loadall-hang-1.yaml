# The seed's Devils Hedron: a Sierpinski tetrahed1, 0.7  
,1}0]   - plane_fold: {normal: [0.71, 0, 0.71]}
    - plane_fold: {normal: [0, 0.71, 0.71]}
    - sphere_fold: {min_radius2: 0.25, fixed_radius2: 1.00}
camera:
  position: [0, 0, 4]
