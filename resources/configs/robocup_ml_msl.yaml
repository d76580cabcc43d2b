%YAML:1.0
---
# Pipeline config for the RoboCup MSL frames in ../shared/data/real/robocup-ml-msl (RoboCup 2023
# Bordeaux, 608x800, a fisheye-like wide lens, no camera pose). Tuned once for the source: the colour
# ranges, and the goal-post search for its small goals.
green:
   h_min: 45
   h_max: 85
   s_min: 80
   s_max: 255
   v_min: 50
   v_max: 255
white:
   h_min: 0
   h_max: 179
   s_min: 0
   s_max: 60
   v_min: 110
   v_max: 255
# The goals are far and thin here (4-8 px wide, 30-40 px tall): search at full resolution.
goal_posts:
   # Without a camera pose there is no metric height test to weed out the extra vertical edges.
   value_edges: 0
   scale: 1
   no_pose_min_length_px: 20
   crossbar_search_ratio: 0.35
   # The MSL goal: 2 m wide, 1 m high, posts 0.125 m (the bright-bar test's width without a pose).
   goal_width_m: 2.0
   goal_height_m: 1.0
   post_diameter_m: 0.125
obstacles:
   # The halls' black ceilings make the dark-hall test true, but the fields are evenly lit: the
   # shadow rules (for one spotlight in a dark hall) would take the robots' black bases for shadows.
   shadow_ratio: 0.0
   solid_ratio: 0.0
# MSL balls are yellow (H 25-35, S 130-210, V 85-135 measured on the labelled balls): their outline
# comes from this range. The shipped model's colour prototypes are of white balls, so the colour
# check is off here.
ball_colour:
   h_min: 18
   h_max: 42
   s_min: 90
   s_max: 255
   v_min: 60
   v_max: 255
ball:
   colour_check: false
