%YAML:1.0
---
length_m: 9
width_m: 6
line_width_m: 0.05
centre_circle_diameter_m: 1.5
goal_area_length_m: 1
goal_area_width_m: 5
penalty_mark_distance_m: 1.8
penalty_mark_size_m: 0.1
goal_width_m: 2.6
goal_height_m: 1.2
goal_depth_m: 0.6
goal_post_diameter_m: 0.1
border_strip_m: 0.7
