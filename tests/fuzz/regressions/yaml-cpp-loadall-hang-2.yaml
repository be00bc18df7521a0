,v!ersion: 1
fractal:
! od: {normal: [0.71, 0.71, 0]}
camera: {position: [0, 0, ~4]}
ligth: {direction: [-1, -1, -1]}
