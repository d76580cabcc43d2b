%YAML:1.0
---
image_width: 640
image_height: 480
camera_matrix: !!opencv-matrix
   rows: 100000
   cols: 100000
   dt: d
   data: [ 316.8, 0, 321.4 ]
distortion_coefficients: [0.1, 0.01, 0, 0]
