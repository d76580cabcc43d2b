%YAML:1.0
---
calibration_time: "2026-12-13 10:42:00"
nr_of_frames: 25
image_width: 800
image_height: 600
board_width: 9
board_height: 6
square_size: 0.025
board_kind: chessboard
aspectRatio: 1.
distortion_model: fisheye
camera_matrix: !!opencv-matrix
   rows: 3
   cols: 3
   dt: d
   data: [ 300., 0., 400., 0., 300., 300., 0., 0., 1. ]
distortion_coefficients: !!opencv-matrix
   rows: 4
   cols: 1
   dt: d
   data: [ 0.05, -0.01, 0.002, -0.0005 ]
avg_reprojection_error: 0.31
per_view_reprojection_errors: !!opencv-matrix
   rows: 2
   cols: 1
   dt: f
   data: [ 0.3, 0.32 ]
