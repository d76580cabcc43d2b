%YAML:1.0
---
# The paper's pipeline as it specifies it (Farazi, Allgeuer, Behnke 2015): every rule this project
# adds is switched off, and the added image processing (scaling, morphology, blur, erosion,
# per-strip Hough, V edges) is undone. For comparing against the defaults with the same harness:
#   soccer-vision-cli detect REC --config resources/configs/paper.yaml --out paper.det
#   soccer-vision-cli evaluate REC --detections paper.det
# Added parts with no switch stay on: the line stage's relative white check and its normals laid
# across the segment in the image (with their length on the ground, as the paper's). Colour
# ranges and the paper's own thresholds: the defaults. docs/pipeline.md lists every added rule.
relative_white:
   enabled: 0
relative_black:
   enabled: 0
field_boundary:
   scale: 1
   open_px: 0
   close_px: 0
   min_region_fraction: 0.0
ball:
   min_fill: 0.0
   field_margin_px: -1
   close_px: 0
field_lines:
   blur_px: 0
   field_erode_px: 0
   min_normal_px: 1.0
   normal_half_length_m: 0.06
   min_report_length_m: 0.001
   saturation_weight: 0
   white_saturation_drop: 0
centre_circle:
   unmerged_segments: 0
   check_image: 0
   chord_tolerance: 0
   cluster: 0
   all_pairs_agree: 0
goal_posts:
   # the paper: a crossbar must be near candidates beyond 2 m
   scale: 1
   strip_px: 4096
   value_edges: 0
   require_line_at_base: 0
   line_through_min_t: 0.0
   trim_long: 0
   min_height_ratio: 0.0
   crossbar_distance_m: 2.0
   base_search_gap_px: 0
   recentre_base: 0
   extend_up: 0
   grass_on_axis_px: 0
   crossbar_local_contrast: 0
   min_bar_fraction: 0.0
   back_frame_min_m: 5.0   # the back-frame rule for posts exactly 5 m apart only: in effect off
   back_frame_max_m: 5.0
   goal_mouth_rule: 0
   min_field_under_base: 0.0
   on_robot_margin_px: -1
obstacles:
   touching_feet_px: -1
   position_from_nearest_feet: 0
   stacked_on_wide_parts: 0
   open_px: 0
   darkness_ratio: 1.0
   surround_min_px: 1
   max_white_surround: 1.0
   max_width_m: 10.0
   feet_height_m: 0.0
   min_green_below: 0.0
   post_min_height_m: 0.0
   shadow_ratio: 0.0
   solid_ratio: 0.0
   min_standing_fraction: 0.0
   ball_diameter_m: 0.0
   skip_balls: 0
   ball_shadow_reach: 0.0
