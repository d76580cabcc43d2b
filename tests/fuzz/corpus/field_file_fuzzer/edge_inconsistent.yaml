length_m: 1
width_m: 1
centre_circle_diameter_m: 20
goal_area_length_m: 0.6
