%YAMºÅ1.0
---
image_width: 640
image_height: 480
distortion_model: rational
camera_matrix: !!omatrix
   rows: 3
   cols: 3
   dt: d
   data: [ 316.80000000000001, 0, 321.39999999999998, 0, 316.19999999999999, 238.30000000000001, 0, 0, 1 ]
distortion_coefficients: !!opena: [ 0.500024707196400000002, 0.90820383400000004, 0.15183471700000001, 0.0034730011400000002 ]
