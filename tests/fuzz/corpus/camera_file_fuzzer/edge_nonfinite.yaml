image_width: 640
image_height: 480
camera_matrix: [1e308, 0, 1e308, 0, -1e308, nan, 0, 0, 1]
distortion_coefficients: {rows: 1, cols: 4, data: [.inf, 0, 0, 0]}
