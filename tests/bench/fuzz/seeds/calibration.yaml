%YAML:1.0
---
image_width: 640
image_height: 480
camera_matrix: !!opencv-matrix
   rows: 3
   cols: 3
   dt: d
   data: [ 608., 0., 320., 0., 608., 240., 0., 0., 1. ]
distortion_coefficients: !!opencv-matrix
   rows: 1
   cols: 5
   dt: d
   data: [ -1.0000000000000001e-01, 2.9999999999999999e-02, 0., 0., 0. ]
tank_homography: !!opencv-matrix
   rows: 3
   cols: 3
   dt: d
   data: [ 1.9959283448165539e-03, -2.7758873209308514e-11,
       -6.3869705701703816e-01, -4.3368086899420180e-20,
       -1.9360504109064479e-03, 4.5028141140937805e-01,
       1.0246095247994057e-19, 1.3297876327914731e-04, 1. ]
