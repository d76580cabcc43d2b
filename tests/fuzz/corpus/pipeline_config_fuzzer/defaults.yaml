%YAML:1.0
---
# soccer-vision pipeline config. Every key is optional: a key left out keeps its default.
# field green (OpenCV 8-bit HSV: H 0..179, S and V 0..255; h_min > h_max wraps)
green:
   h_min: 30
   h_max: 90
   s_min: 60
   s_max: 255
   v_min: 25
   v_max: 255
# white: lines, goal posts, the ball
white:
   h_min: 0
   h_max: 179
   s_min: 0
   s_max: 70
   v_min: 150
   v_max: 255
# black: the feet of robots (obstacles)
black:
   h_min: 0
   h_max: 179
   s_min: 0
   s_max: 255
   v_min: 0
   v_max: 45
# the ball's main colour, whose outlines are the ball candidates (white: unsaturated, not dark)
ball_colour:
   h_min: 0
   h_max: 179
   s_min: 0
   s_max: 90
   v_min: 50
   v_max: 255
# beyond the paper: white's v_min follows the field's brightness in dim light
relative_white:
   enabled: 1   # lower white.v_min to factor times the field's median V when that is lower (1: on, 0: off)
   factor: 1.3   # of the median V of the green pixels inside the field boundary [1.0, 5.0]
   v_floor: 60   # lowest v_min this may give [0, 255]
# beyond the paper: black's v_max follows the field's brightness in dim light
relative_black:
   enabled: 1   # lower black.v_max to factor times the field's median V when that is lower (1: on, 0: off)
   factor: 0.4   # of the median V of the green pixels inside the field boundary [0.05, 1.0]
# green regions below the horizon, hull in the undistorted plane
field_boundary:
   scale: 2   # components are found at 1/scale resolution [1, 4]
   min_region_area_px: 400   # smaller green regions are ignored (full-resolution px) [1, 1000000]
   max_regions: 8   # at most this many regions, by size and closeness to the image bottom [1, 1000]
   contour_epsilon_px: 1.5   # Ramer-Douglas-Peucker tolerance on region outlines (px at 1/scale) [0.0, 50.0]
   edge_points: 12   # intermediate points per hull edge when distorting back [0, 100]
   open_px: 3   # opening kernel removing green speckle off the field (px at 1/scale; 0: off) [0, 15]
   close_px: 3   # closing kernel bridging thin gaps in the green mask (px at 1/scale; 0: off) [0, 15]
   min_region_fraction: 0.02   # regions smaller than this fraction of the largest are ignored [0.0, 1.0]
# white outlines with a third of a ball's circle, the colour histograms, the HOG cascade
ball:
   enabled: 1   # run the ball stage (1: on, 0: off)
   diameter_m: 0.2   # the ball's diameter (FIFA size 4: about 0.2), m [0.01, 1.0]
   contour_epsilon_px: 1.0   # Ramer-Douglas-Peucker tolerance on the white outlines, px [0.0, 10.0]
   min_outline_px: 10   # white outlines with fewer contour points are ignored [3, 10000]
   min_arc_fraction: 0.3333333333333333   # share of the circle the outline must cover (paper: a third) [0.01, 1.0]
   radius_tolerance: 0.3   # with a pose: the radius within this fraction of a ball's there [0.01, 0.99]
   min_radius_px: 4.0   # without a pose: smallest ball radius, px [1.0, 500.0]
   max_radius_px: 60.0   # without a pose: largest ball radius, px [1.0, 500.0]
   outline_tolerance: 0.15   # outline points this close to the circle (fraction of the radius) lie on it [0.01, 0.5]
   max_chord_span: 4   # chords at most this many outline edges apart vote for a centre together [1, 20]
   field_margin_px: 2   # the circle's lowest point inside the field, within this, px (beyond the paper; -1: off) [-1, 100]
   min_fill: 0.2   # share of the circle's inner disc in the ball's colour, at least (beyond the paper; 0: off) [0.0, 1.0]
   max_candidates: 32   # most candidates per frame (by arc covered) [1, 1000]
   close_px: 3   # closing of the ball's colour mask against speckle in dim light, px (0: off) [0, 15]
   colour_check: 1   # candidates' HSV histograms must be close to the ball's (Bhattacharyya) (1: on, 0: off)
   max_colour_distance: 0.0   # largest mean Bhattacharyya distance (0: the model's learned one) [0.0, 1.0]
   partial_arc_fraction: 0.6   # candidates covering less of their circle need more of the cascade (beyond the paper; 0: off) [0.0, 1.0]
   partial_min_probability: 0.7   # ...and are reported from this probability on [0.5, 1.0]
   cascade: 1   # the HOG/AdaBoost cascade classifies the candidates (1: on, 0: off)
   min_probability: 0.6   # balls the cascade accepts are reported from this probability on (0.5: its thresholds) [0.5, 1.0]
# Canny on V, Hough segments, the V_W/V_G/V_E checks, Algorithms 2 and 3
field_lines:
   blur_px: 3   # Gaussian kernel on V before Canny (odd; 0 or 1: none) [0, 9]
   canny_low: 25.0   # Canny hysteresis low threshold on V [1.0, 1000.0]
   canny_high: 75.0   # Canny hysteresis high threshold on V [1.0, 1000.0]
   hough_rho_px: 1.0   # HoughLinesP distance resolution, px [0.1, 10.0]
   hough_theta_deg: 1.0   # HoughLinesP angle resolution, deg [0.1, 10.0]
   hough_threshold: 18   # HoughLinesP accumulator votes [1, 1000]
   hough_min_length_px: 16.0   # shortest Hough segment, px [1.0, 2000.0]
   hough_max_gap_px: 4.0   # largest gap bridged within a segment, px [0.0, 100.0]
   field_erode_px: 5   # erosion of the field mask so its own edge is not a line, px [0, 50]
   check_points: 10   # equally spaced check points per segment (the paper's ten) [2, 50]
   normal_half_length_m: 0.08   # length of each normal on the ground (the paper: about 5 cm), m [0.001, 0.5]
   min_normal_px: 4.0   # ...but at least this long in the image, px [1.0, 50.0]
   white_contrast: 10   # white check: V of the brightest normal pixel over the normal's ends [0, 255]
   white_saturation_drop: 30   # white check: ...and S this far below both ends' (beyond the paper; 0: off) [0, 255]
   min_v_w: 5   # V_W threshold (of check_points) [0, 50]
   min_v_g: 11   # V_G threshold (of 2 * check_points) [0, 100]
   min_v_e: 10   # V_E threshold (of 2 * check_points) [0, 100]
   max_distance_m: 6.0   # segments reaching farther on the ground are dropped, m [0.1, 50.0]
   merge_max_distance_m: 0.25   # Algorithm 3: MinDistance threshold, m (paper: 0.25) [0.001, 10.0]
   merge_max_angle_deg: 15.0   # Algorithm 3: AngleDiff threshold, deg (paper: 15) [0.1, 90.0]
   min_report_length_m: 1.0   # shorter merged lines (eq. 1 gives them 0) only feed the circle, m [0.001, 100.0]
   saturation_weight: 0.35   # Canny and the white check read V + this * (grass S - S) (beyond the paper; 0: V) [0.0, 2.0]
   image_normal_half_px: 8.0   # without a pose: the normals' half length at the bottom row, px [1.0, 50.0]
   image_merge_distance_px: 20.0   # without a pose: segments this close merge (Algorithm 3 in the image), px [0.01, 100.0]
   image_min_report_length_px: 40.0   # without a pose: shorter merged lines are not reported, px [0.01, 10000.0]
# Algorithm 1 over the short merged lines (and unmerged segments), candidates checked in the image
centre_circle:
   max_segment_length_m: 1.2   # merged lines shorter than this feed Algorithm 1, m [0.01, 10.0]
   unmerged_segments: 1   # the accepted segments before merging (as short) feed Algorithm 1 too (beyond the paper) (1: on, 0: off)
   check_image: 1   # a candidate centre must show as a circle in the image (beyond the paper) (1: on, 0: off)
   evidence_samples: 72   # points around a candidate circle looked at in the image [8, 720]
   evidence_min_in_view: 12   # fewer of them in view: the candidate is rejected [1, 720]
   evidence_min_on_line: 0.7   # share of the points in view that must be on a bright line [0.0, 1.0]
   evidence_white_contrast: 9   # V over the grass inside and outside the circle that is a line [0, 255]
   evidence_search_px: 2   # half-size of the window searched for the line at each point, px [0, 10]
   evidence_grass_offset_m: 0.15   # grass references inside and outside the circle, on the ground, m [0.001, 1.0]
   evidence_grass_min_px: 4.0   # ...and at least this far in the image, px [1.0, 50.0]
   evidence_max_distance_m: 6.0   # points of the circle farther from the robot are not looked at, m [0.01, 50.0]
   max_candidates: 8   # clusters of centre estimates tried against the image, largest first [1, 100]
   max_segments: 300   # with more short segments, only the longest this many are paired (a bound on the work) [3, 100000]
   radius_m: 0.75   # centre circle radius, m (paper: 0.75) [0.01, 10.0]
   radius_tolerance_m: 0.12   # |DistanceToLine(C, X) - radius| below this, m [0.001, 5.0]
   min_points: 5   # |P| needed (paper: 5) [1, 10000]
   max_spread_m: 0.75   # MaxPtDistance(P) below this, m (paper: 0.75) [0.001, 10.0]
   chord_tolerance: 1   # widen the radius tolerance by each segment's chord sagitta (beyond the paper) (1: on, 0: off)
   cluster: 1   # P is the largest cluster of centre estimates (beyond the paper) (1: on, 0: off)
   all_pairs_agree: 1   # fewer points suffice when every pair of 3+ segments agrees (beyond the paper) (1: on, 0: off)
# white-mask Hough segments, merged, then the paper's rejections and the hue check
goal_posts:
   scale: 2   # the white mask is searched at 1/scale resolution [1, 4]
   strip_px: 128   # Hough runs per vertical strip this wide, full-resolution px [16, 4096]
   value_edges: 1   # also use V-channel edges next to white pixels (beyond the paper) (1: on, 0: off)
   value_canny_low: 25.0   # Canny on V for the posts: low threshold [1.0, 1000.0]
   value_canny_high: 75.0   # Canny on V for the posts: high threshold [1.0, 1000.0]
   require_line_at_base: 1   # a post's base stands on a painted line (beyond the paper) (1: on, 0: off)
   base_line_radius_m: 0.12   # ring around the base searched for that line, m [0.01, 1.0]
   base_line_contrast: 12   # the line's V over the ring's median, at least [0, 255]
   base_on_found_line_m: 0.2   # a found field line this close to the base, m (0: off)... [0.0, 1.0]
   found_line_contrast: 6   # ...lets this much contrast on the ring do [0, 255]
   line_through_min_t: 6.0   # or a straight line through the base this sure (t statistic; 0: off) [0.0, 1000.0]
   line_through_length_m: 0.5   # that line looked for this far on each side of the post, m [0.01, 2.0]
   line_through_min_angle_deg: 30.0   # that line at least this far from the line of sight, deg [0.0, 89.9]
   base_line_on_line_channel: 1   # both base-line tests read the line stage's channel, not V (beyond the paper) (1: on, 0: off)
   hough_threshold: 12.0   # HoughLinesP accumulator votes (at 1/scale) [1.0, 1000.0]
   hough_min_length_px: 14.0   # shortest Hough segment, full-resolution px [1.0, 2000.0]
   hough_max_gap_px: 4.0   # largest gap bridged within a segment, px [0.0, 100.0]
   max_vertical_angle_deg: 12.0   # vertical candidates: angle to the world vertical, deg [0.1, 45.0]
   min_horizontal_angle_deg: 55.0   # crossbar candidates: angle to the world vertical, deg [45.0, 90.0]
   merge_max_distance: 0.02   # Algorithm 3 in the normalized image plane: distance (unitless) [1e-04, 1.0]
   merge_max_angle_deg: 6.0   # Algorithm 3 in the normalized image plane: angle, deg [0.1, 90.0]
   min_length_ratio: 0.3   # shortest post, as a fraction of its expected visible length [0.01, 1.0]
   max_length_ratio: 1.35   # longest post, as a multiple of its expected length [1.0, 10.0]
   trim_long: 1   # a longer candidate is cut at the expected top instead of rejected (1: on, 0: off)
   min_height_ratio: 0.85   # a post's top reaches this fraction of goal_height_m (unless cut by the image edge) [0.0, 1.0]
   goal_height_m: 1.2   # crossbar height, m [0.1, 5.0]
   goal_width_m: 2.6   # distance between the posts (eq. 3's D), m [0.1, 20.0]
   max_distance_m: 6.0   # farther bases are rejected, m [0.1, 50.0]
   crossbar_distance_m: 0.0   # beyond this a crossbar must be near the post's top, m (paper: 2) [0.0, 50.0]
   crossbar_search_ratio: 0.12   # crossbar search radius, fraction of the post's pixel length [0.01, 5.0]
   base_field_margin_px: 8   # the base may be this far outside the field mask, px [0, 50]
   base_search_gap_px: 3   # extend candidates down the post across gaps up to this, px (0: off) [0, 50]
   recentre_base: 1   # also walk down the middle of the post's white run, keep the lower base (with a pose) (1: on, 0: off)
   extend_up: 1   # also extend candidates up the post, at most to a post's top (with a pose) (1: on, 0: off)
   extend_max_saturation: 80   # ...through white, or unsaturated bright pixels up to this S [0, 255]
   grass_on_axis_px: 3   # a run of this many grass px on a candidate's axis ends the post above it (0 = off) [0, 50]
   grass_half_width_px: 3   # ...grass across this many px each side of the axis [0, 20]
   crossbar_local_contrast: 10   # crossbars also from pixels this much brighter than their window's mean V (0 = off) [0, 255]
   crossbar_local_window_px: 61   # that window's side, full-resolution px [3, 1001]
   crossbar_local_max_saturation: 70   # ...and at most this saturated [0, 255]
   crossbar_local_min_value: 40   # ...and at least this bright (V) [0, 255]
   hue_points: 10   # points of the hue-homogeneity check (paper: 10) [1, 50]
   hue_window_px: 3   # half-size of the window around each point (at most), px [1, 10]
   post_diameter_m: 0.1   # post diameter, for its expected width in the image, m [0.001, 1.0]
   hue_saturation_min: 70   # a window whose mean colour is this saturated, or whose pixels are twice this, shows colour [0, 255]
   hue_value_min: 60   # ... if at least this bright (dark pixels' hue is noise) [0, 255]
   hue_coloured_fraction: 0.3   # a window with more coloured pixels than this changes hue [0.001, 1.0]
   max_hue_changes: 3   # candidates with more changing points are rejected [0, 50]
   min_bar_fraction: 0.3   # share of ten points along a post showing a bright bar as wide as a post, at least (0: off) [0.0, 1.0]
   bar_contrast: 14   # V inside that bar over V just outside it, at least [0, 255]
   duplicate_distance_m: 0.3   # posts with closer bases are one post, m [0.0, 5.0]
   back_frame_min_m: 0.3   # two posts this far apart or more (up to back_frame_max_m): the farther is the net frame, m [0.0, 5.0]
   back_frame_max_m: 1.05   # see back_frame_min_m, m [0.0, 5.0]
   goal_mouth_rule: 1   # a third post between two a goal's width apart is net or back frame (beyond the paper) (1: on, 0: off)
   min_field_under_base: 0.5   # share of grass or white 2..5 px under a post's base, at least (0: off; beyond the paper) [0.0, 1.0]
   on_robot_margin_px: 10   # a post whose base is above a nearer robot's feet, within this many px sideways, is its body (-1: off) [-1, 100]
   robot_height_m: 0.9   # how high a robot's body reaches for that check, m [0.1, 3.0]
   robot_half_width_m: 0.2   # half the width of a robot's body at its arms for that check, m [0.0, 1.0]
   no_pose_min_length_px: 30.0   # without a pose: shortest post, px [1.0, 2000.0]
   no_pose_min_above_field: 0.5   # without a pose: share of a post outside the field mask, at least (0: off) [0.0, 1.0]
   no_pose_require_crossbar: 1   # without a pose: a crossbar must be near the post's top (1: on, 0: off)
   no_pose_bar_test: 1   # without a pose: the bright-bar test, the width from the post's length (1: on, 0: off)
   duplicate_distance_px: 20.0   # without a pose: posts with closer bases are one post, px [0.0, 500.0]
   no_pose_base_on_field: 0   # without a pose: a post's base is not above the field's top edge (beyond the paper) (1: on, 0: off)
   no_pose_base_tolerance: 0.1   # ...by more than this fraction of its length [0.0, 1.0]
   no_pose_crossbar_bar: 1   # without a pose: the crossbar at a post's top is a bright bar as thick as the post (beyond the paper) (1: on, 0: off)
   no_pose_min_crossbar_ratio: 0.5   # ...over this fraction of the post's length [0.05, 3.0]
   no_pose_require_partner: 1   # without a pose: a post has a partner at the goal's width (beyond the paper) (1: on, 0: off)
   no_pose_partner_max_length_ratio: 3.0   # ...at most this many times as long, or as short [1.0, 10.0]
   no_pose_partner_camera_ratio: 1.0   # ...the camera's height over the crossbar's, at most (base rows) [0.0, 10.0]
   no_pose_partner_tolerance: 0.3   # ...the bounds widened by this fraction of the longer post's length [0.0, 1.0]
   no_pose_goal_mouth_rule: 1   # without a pose: a shorter post between two partners is inside the goal (beyond the paper) (1: on, 0: off)
   no_pose_fence_rule: 1   # without a pose: three or more evenly spaced verticals of one length are a fence (beyond the paper) (1: on, 0: off)
# black components inside the field, the own body masked
obstacles:
   min_area_px: 25   # smaller black components are ignored, px [1, 1000000]
   min_distance_m: 0.2   # nearest obstacle distance, m [0.0, 50.0]
   max_distance_m: 7.0   # farthest obstacle distance, m [0.01, 50.0]
   cluster_distance_m: 0.3   # feet closer than this are one robot, m [0.0, 5.0]
   touching_feet_px: 2   # components whose boxes come this close in the image are one robot, px (-1: off) [-1, 50]
   position_from_nearest_feet: 1   # a robot stands at its nearest feet, not at all its dark parts (beyond the paper) (1: on, 0: off)
   stacked_on_wide_parts: 1   # a dark part above one wider than feet is part of that body (beyond the paper) (1: on, 0: off)
   open_px: 3   # opening kernel against speckle in the black mask (0: off) [0, 15]
   darkness_ratio: 0.35   # a component's mean V over the surrounding green's, at most [0.01, 1.0]
   surround_min_px: 30   # green pixels needed around a component [1, 1000000]
   max_white_surround: 0.5   # components ringed by more white than this are patterns, not feet [0.01, 1.0]
   max_width_m: 0.7   # components wider on the ground than this are not robots, m [0.01, 10.0]
   feet_height_m: 0.15   # ...measured over its rows up to this high above its foot, m (beyond the paper; 0: its box) [0.0, 1.0]
   min_green_below: 0.3   # share of green 2..6 px under a component's lowest row (feet stand on grass) [0.0, 1.0]
   post_min_height_m: 0.35   # a component this tall (at its foot's distance)... (0: off) [0.0, 5.0]
   post_max_width_m: 0.13   # ...and at most this wide on the ground is a goal post in its own shade, m (0: off) [0.0, 1.0]
   shadow_ratio: 0.2   # pixels darker than this fraction of the lit grass around are shadow, not foot (0: off) [0.0, 0.99]
   solid_ratio: 0.08   # a foot's lowest point comes from its pixels above this fraction of the lit grass, opened 3x3 (0: off) [0.0, 0.99]
   dark_hall_share: 0.2   # the two shadow rules apply when this share of what is not grass is unlit (0: always) [0.0, 1.0]
   dark_hall_v: 16   # pixels darker than this V are unlit, for dark_hall_share [1, 255]
   standing_low_m: 0.25   # lowest of the points checked above a foot for a standing body, m [0.01, 2.0]
   standing_high_m: 0.45   # highest of the points checked above a foot, m [0.01, 2.0]
   min_standing_fraction: 0.4   # share of those points off the green, at least (0: off) [0.0, 1.0]
   skip_balls: 1   # black components inside a ball the ball stage found are its patches (1: on, 0: off)
   ball_shadow_reach: 2.5   # ...or starting inside it, within 1.5 radii sideways and this many below its centre (its shadow; 0: off) [0.0, 10.0]
   ball_diameter_m: 0.2   # white at half this height above it and none at 1.5 times: a ball's shadow (0: off) [0.0, 0.5]
   body_min_m: [-0.12, -0.13, 0.0]   # own body box, ego frame: lower corner [x, y, z], m
   body_max_m: [0.16, 0.13, 0.51]   # own body box, ego frame: upper corner [x, y, z], m
   body_dilate_px: 6   # grow the own-body mask by this much, px [0, 50]
