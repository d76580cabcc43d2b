length_m: 14
width_m: 9
goal_width_m: 2.6
