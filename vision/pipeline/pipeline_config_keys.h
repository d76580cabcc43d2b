#pragma once
// The pipeline config's key table: every key of the config file with its range and meaning, in
// the file's order. One visitor over it reads a file, one writes it (with the comments), one lists
// the keys for editors (pipeline_parameters.h), so none of them can drift from the others. A
// visitor implements Range (an HSV colour class), Section, Int, Bool, Real and Vec3.
// Private to vision/pipeline: include only from its .cpp files.
#include "vision/pipeline/pipeline_config.h"

namespace sv::vision::config_keys {

template <typename V>
void VisitConfig(PipelineConfig& c, V& v) {
  v.Range("green", c.green, "field green (OpenCV 8-bit HSV: H 0..179, S and V 0..255; h_min > h_max wraps)");
  v.Range("white", c.white, "white: lines, goal posts, the ball");
  v.Range("black", c.black, "black: the feet of robots (obstacles)");
  v.Range("ball_colour", c.ball_colour, "the ball's main colour, whose outlines are the ball candidates (white: unsaturated, not dark)");
  v.Section("relative_white", "beyond the paper: white's v_min follows the field's brightness in dim light", [&] {
    v.Bool("enabled", c.relative_white.enabled, "lower white.v_min to factor times the field's median V when that is lower");
    v.Real("factor", c.relative_white.factor, 1, 5, "of the median V of the green pixels inside the field boundary");
    v.Int("v_floor", c.relative_white.v_floor, 0, 255, "lowest v_min this may give");
  });
  v.Section("field_boundary", "green regions below the horizon, hull in the undistorted plane", [&] {
    FieldBoundaryOptions& f = c.field_boundary;
    v.Int("scale", f.scale, 1, 4, "components are found at 1/scale resolution");
    v.Int("min_region_area_px", f.min_region_area_px, 1, 1000000, "smaller green regions are ignored (full-resolution px)");
    v.Int("max_regions", f.max_regions, 1, 1000, "at most this many regions, by size and closeness to the image bottom");
    v.Real("contour_epsilon_px", f.contour_epsilon_px, 0, 50, "Ramer-Douglas-Peucker tolerance on region outlines (px at 1/scale)");
    v.Int("edge_points", f.edge_points, 0, 100, "intermediate points per hull edge when distorting back");
    v.Int("open_px", f.open_px, 0, 15, "opening kernel removing green speckle off the field (px at 1/scale; 0: off)");
    v.Int("close_px", f.close_px, 0, 15, "closing kernel bridging thin gaps in the green mask (px at 1/scale; 0: off)");
    v.Real("min_region_fraction", f.min_region_fraction, 0, 1, "regions smaller than this fraction of the largest are ignored");
  });
  v.Section("ball", "white outlines with a third of a ball's circle, the colour histograms, the HOG cascade", [&] {
    BallOptions& b = c.ball;
    v.Bool("enabled", b.enabled, "run the ball stage");
    v.Real("diameter_m", b.candidates.diameter_m, 0.01, 1, "the ball's diameter (FIFA size 4: about 0.2), m");
    v.Real("contour_epsilon_px", b.candidates.contour_epsilon_px, 0, 10, "Ramer-Douglas-Peucker tolerance on the white outlines, px");
    v.Int("min_outline_px", b.candidates.min_outline_px, 3, 10000, "white outlines with fewer contour points are ignored");
    v.Real("min_arc_fraction", b.candidates.min_arc_fraction, 0.01, 1, "share of the circle the outline must cover (paper: a third)");
    v.Real("radius_tolerance", b.candidates.radius_tolerance, 0.01, 0.99, "with a pose: the radius within this fraction of a ball's there");
    v.Real("min_radius_px", b.candidates.min_radius_px, 1, 500, "without a pose: smallest ball radius, px");
    v.Real("max_radius_px", b.candidates.max_radius_px, 1, 500, "without a pose: largest ball radius, px");
    v.Real("outline_tolerance", b.candidates.outline_tolerance, 0.01, 0.5, "outline points this close to the circle (fraction of the radius) lie on it");
    v.Int("max_chord_span", b.candidates.max_chord_span, 1, 20, "chords at most this many outline edges apart vote for a centre together");
    v.Int("field_margin_px", b.candidates.field_margin_px, -1, 100, "the circle's lowest point inside the field, within this, px (beyond the paper; -1: off)");
    v.Real("min_fill", b.candidates.min_fill, 0, 1, "share of the circle's inner disc in the ball's colour, at least (beyond the paper; 0: off)");
    v.Int("max_candidates", b.candidates.max_candidates, 1, 1000, "most candidates per frame (by arc covered)");
    v.Int("close_px", b.close_px, 0, 15, "closing of the ball's colour mask against speckle in dim light, px (0: off)");
    v.Bool("colour_check", b.colour_check, "candidates' HSV histograms must be close to the ball's (Bhattacharyya)");
    v.Real("max_colour_distance", b.max_colour_distance, 0, 1, "largest mean Bhattacharyya distance (0: the model's learned one)");
    v.Bool("cascade", b.cascade, "the HOG/AdaBoost cascade classifies the candidates");
    v.Real("min_probability", b.min_probability, 0.5, 1, "balls the cascade accepts are reported from this probability on (0.5: its thresholds)");
  });
  v.Section("field_lines", "Canny on V, Hough segments, the V_W/V_G/V_E checks, Algorithms 2 and 3", [&] {
    FieldLineOptions& l = c.field_lines;
    v.Int("blur_px", l.blur_px, 0, 9, "Gaussian kernel on V before Canny (odd; 0 or 1: none)");
    v.Real("canny_low", l.canny_low, 1, 1000, "Canny hysteresis low threshold on V");
    v.Real("canny_high", l.canny_high, 1, 1000, "Canny hysteresis high threshold on V");
    v.Real("hough_rho_px", l.hough_rho_px, 0.1, 10, "HoughLinesP distance resolution, px");
    v.Real("hough_theta_deg", l.hough_theta_deg, 0.1, 10, "HoughLinesP angle resolution, deg");
    v.Int("hough_threshold", l.hough_threshold, 1, 1000, "HoughLinesP accumulator votes");
    v.Real("hough_min_length_px", l.hough_min_length_px, 1, 2000, "shortest Hough segment, px");
    v.Real("hough_max_gap_px", l.hough_max_gap_px, 0, 100, "largest gap bridged within a segment, px");
    v.Int("field_erode_px", l.field_erode_px, 0, 50, "erosion of the field mask so its own edge is not a line, px");
    v.Int("check_points", l.check_points, 2, 50, "equally spaced check points per segment (the paper's ten)");
    v.Real("normal_half_length_m", l.normal_half_length_m, 0.001, 0.5, "length of each normal on the ground (about 5 cm), m");
    v.Real("min_normal_px", l.min_normal_px, 1, 50, "...but at least this long in the image, px");
    v.Int("white_contrast", l.white_contrast, 0, 255, "white check: V of the brightest normal pixel over the normal's ends");
    v.Int("white_saturation_drop", l.white_saturation_drop, 0, 255, "white check: ...and S this far below both ends' (beyond the paper; 0: off)");
    v.Int("min_v_w", l.min_v_w, 0, 50, "V_W threshold (of check_points)");
    v.Int("min_v_g", l.min_v_g, 0, 100, "V_G threshold (of 2 * check_points)");
    v.Int("min_v_e", l.min_v_e, 0, 100, "V_E threshold (of 2 * check_points)");
    v.Real("max_distance_m", l.max_distance_m, 0.1, 50, "segments reaching farther on the ground are dropped, m");
    v.Real("merge_max_distance_m", l.merge.max_distance, 0.001, 10, "Algorithm 3: MinDistance threshold, m (paper: 0.25)");
    v.Real("merge_max_angle_deg", l.merge.max_angle_deg, 0.1, 90, "Algorithm 3: AngleDiff threshold, deg (paper: 15)");
    v.Real("min_report_length_m", l.min_report_length_m, 0.001, 100, "shorter merged lines (eq. 1 gives them 0) only feed the circle, m");
    v.Real("saturation_weight", l.saturation_weight, 0, 2, "Canny and the white check read V + this * (grass S - S) (beyond the paper; 0: V)");
    v.Real("image_normal_half_px", l.image_normal_half_px, 1, 50, "without a pose: the normals' half length at the bottom row, px");
    v.Real("image_merge_distance_px", l.image_merge_distance_px, 0.01, 100, "without a pose: segments this close merge (Algorithm 3 in the image), px");
    v.Real("image_min_report_length_px", l.image_min_report_length_px, 0.01, 10000, "without a pose: shorter merged lines are not reported, px");
  });
  v.Section("centre_circle", "Algorithm 1 over the short merged lines (and unmerged segments), candidates checked in the image", [&] {
    CentreCircleOptions& cc = c.centre_circle;
    v.Real("max_segment_length_m", cc.max_segment_length_m, 0.01, 10, "merged lines shorter than this feed Algorithm 1, m");
    v.Bool("unmerged_segments", cc.unmerged_segments, "the accepted segments before merging (as short) feed Algorithm 1 too (beyond the paper)");
    v.Bool("check_image", cc.check_image, "a candidate centre must show as a circle in the image (beyond the paper)");
    v.Int("evidence_samples", cc.evidence.samples, 8, 720, "points around a candidate circle looked at in the image");
    v.Int("evidence_min_in_view", cc.evidence.min_in_view, 1, 720, "fewer of them in view: the candidate is rejected");
    v.Real("evidence_min_on_line", cc.evidence.min_on_line, 0, 1, "share of the points in view that must be on a bright line");
    v.Int("evidence_white_contrast", cc.evidence.white_contrast, 0, 255, "V over the grass inside and outside the circle that is a line");
    v.Int("evidence_search_px", cc.evidence.search_px, 0, 10, "half-size of the window searched for the line at each point, px");
    v.Real("evidence_grass_offset_m", cc.evidence.grass_offset_m, 0.001, 1, "grass references inside and outside the circle, on the ground, m");
    v.Real("evidence_grass_min_px", cc.evidence.grass_min_px, 1, 50, "...and at least this far in the image, px");
    v.Real("evidence_max_distance_m", cc.evidence.max_distance_m, 0.01, 50, "points of the circle farther from the robot are not looked at, m");
    v.Int("max_candidates", cc.fit.max_candidates, 1, 100, "clusters of centre estimates tried against the image, largest first");
    v.Int("max_segments", cc.fit.max_segments, 3, 100000, "with more short segments, only the longest this many are paired (a bound on the work)");
    v.Real("radius_m", cc.fit.radius_m, 0.01, 10, "centre circle radius, m (paper: 0.75)");
    v.Real("radius_tolerance_m", cc.fit.radius_tolerance_m, 0.001, 5, "|DistanceToLine(C, X) - radius| below this, m");
    v.Int("min_points", cc.fit.min_points, 1, 10000, "|P| needed (paper: 5)");
    v.Real("max_spread_m", cc.fit.max_spread_m, 0.001, 10, "MaxPtDistance(P) below this, m (paper: 0.75)");
    v.Bool("chord_tolerance", cc.fit.chord_tolerance, "widen the radius tolerance by each segment's chord sagitta (beyond the paper)");
    v.Bool("cluster", cc.fit.cluster, "P is the largest cluster of centre estimates (beyond the paper)");
    v.Bool("all_pairs_agree", cc.fit.all_pairs_agree, "fewer points suffice when every pair of 3+ segments agrees (beyond the paper)");
  });
  v.Section("goal_posts", "white-mask Hough segments, merged, then the paper's rejections and the hue check", [&] {
    GoalPostOptions& g = c.goal_posts;
    v.Int("scale", g.scale, 1, 4, "the white mask is searched at 1/scale resolution");
    v.Int("strip_px", g.strip_px, 16, 4096, "Hough runs per vertical strip this wide, full-resolution px");
    v.Bool("value_edges", g.value_edges, "also use V-channel edges next to white pixels (beyond the paper)");
    v.Real("value_canny_low", g.value_canny_low, 1, 1000, "Canny on V for the posts: low threshold");
    v.Real("value_canny_high", g.value_canny_high, 1, 1000, "Canny on V for the posts: high threshold");
    v.Bool("require_line_at_base", g.require_line_at_base, "a post's base stands on a painted line (beyond the paper)");
    v.Real("base_line_radius_m", g.base_line_radius_m, 0.01, 1, "ring around the base searched for that line, m");
    v.Int("base_line_contrast", g.base_line_contrast, 0, 255, "the line's V over the ring's median, at least");
    v.Real("base_on_found_line_m", g.base_on_found_line_m, 0, 1, "a found field line this close to the base, m (0: off)...");
    v.Int("found_line_contrast", g.found_line_contrast, 0, 255, "...lets this much contrast on the ring do");
    v.Real("line_through_min_t", g.line_through_min_t, 0, 1000, "or a straight line through the base this sure (t statistic; 0: off)");
    v.Real("line_through_length_m", g.line_through_length_m, 0.01, 2, "that line looked for this far on each side of the post, m");
    v.Real("line_through_min_angle_deg", g.line_through_min_angle_deg, 0, 89.9, "that line at least this far from the line of sight, deg");
    v.Real("hough_threshold", g.hough_threshold, 1, 1000, "HoughLinesP accumulator votes (at 1/scale)");
    v.Real("hough_min_length_px", g.hough_min_length_px, 1, 2000, "shortest Hough segment, full-resolution px");
    v.Real("hough_max_gap_px", g.hough_max_gap_px, 0, 100, "largest gap bridged within a segment, px");
    v.Real("max_vertical_angle_deg", g.max_vertical_angle_deg, 0.1, 45, "vertical candidates: angle to the world vertical, deg");
    v.Real("min_horizontal_angle_deg", g.min_horizontal_angle_deg, 45, 90, "crossbar candidates: angle to the world vertical, deg");
    v.Real("merge_max_distance", g.merge.max_distance, 1e-4, 1, "Algorithm 3 in the normalized image plane: distance (unitless)");
    v.Real("merge_max_angle_deg", g.merge.max_angle_deg, 0.1, 90, "Algorithm 3 in the normalized image plane: angle, deg");
    v.Real("min_length_ratio", g.min_length_ratio, 0.01, 1, "shortest post, as a fraction of its expected visible length");
    v.Real("max_length_ratio", g.max_length_ratio, 1, 10, "longest post, as a multiple of its expected length");
    v.Bool("trim_long", g.trim_long, "a longer candidate is cut at the expected top instead of rejected");
    v.Real("min_height_ratio", g.min_height_ratio, 0, 1, "a post's top reaches this fraction of goal_height_m (unless cut by the image edge)");
    v.Real("goal_height_m", g.goal_height_m, 0.1, 5, "crossbar height, m");
    v.Real("goal_width_m", g.goal_width_m, 0.1, 20, "distance between the posts (eq. 3's D), m");
    v.Real("max_distance_m", g.max_distance_m, 0.1, 50, "farther bases are rejected, m");
    v.Real("crossbar_distance_m", g.crossbar_distance_m, 0, 50, "beyond this a crossbar must be near the post's top, m (paper: 2)");
    v.Real("crossbar_search_ratio", g.crossbar_search_ratio, 0.01, 5, "crossbar search radius, fraction of the post's pixel length");
    v.Int("base_field_margin_px", g.base_field_margin_px, 0, 50, "the base may be this far outside the field mask, px");
    v.Int("base_search_gap_px", g.base_search_gap_px, 0, 50, "extend candidates down the post across gaps up to this, px (0: off)");
    v.Bool("recentre_base", g.recentre_base, "also walk down the middle of the post's white run, keep the lower base (with a pose)");
    v.Bool("extend_up", g.extend_up, "also extend candidates up the post, at most to a post's top (with a pose)");
    v.Int("extend_max_saturation", g.extend_max_saturation, 0, 255, "...through white, or unsaturated bright pixels up to this S");
    v.Int("grass_on_axis_px", g.grass_on_axis_px, 0, 50, "a run of this many grass px on a candidate's axis ends the post above it (0 = off)");
    v.Int("grass_half_width_px", g.grass_half_width_px, 0, 20, "...grass across this many px each side of the axis");
    v.Int("crossbar_local_contrast", g.crossbar_local_contrast, 0, 255, "crossbars also from pixels this much brighter than their window's mean V (0 = off)");
    v.Int("crossbar_local_window_px", g.crossbar_local_window_px, 3, 1001, "that window's side, full-resolution px");
    v.Int("crossbar_local_max_saturation", g.crossbar_local_max_saturation, 0, 255, "...and at most this saturated");
    v.Int("crossbar_local_min_value", g.crossbar_local_min_value, 0, 255, "...and at least this bright (V)");
    v.Int("hue_points", g.hue_points, 1, 50, "points of the hue-homogeneity check (paper: 10)");
    v.Int("hue_window_px", g.hue_window_px, 1, 10, "half-size of the window around each point (at most), px");
    v.Real("post_diameter_m", g.post_diameter_m, 0.001, 1, "post diameter, for its expected width in the image, m");
    v.Int("hue_saturation_min", g.hue_saturation_min, 0, 255, "a window whose mean colour is this saturated, or whose pixels are twice this, shows colour");
    v.Int("hue_value_min", g.hue_value_min, 0, 255, "... if at least this bright (dark pixels' hue is noise)");
    v.Real("hue_coloured_fraction", g.hue_coloured_fraction, 0.001, 1, "a window with more coloured pixels than this changes hue");
    v.Int("max_hue_changes", g.max_hue_changes, 0, 50, "candidates with more changing points are rejected");
    v.Real("min_bar_fraction", g.min_bar_fraction, 0, 1, "share of ten points along a post showing a bright bar as wide as a post, at least (0: off)");
    v.Int("bar_contrast", g.bar_contrast, 0, 255, "V inside that bar over V just outside it, at least");
    v.Real("duplicate_distance_m", g.duplicate_distance_m, 0, 5, "posts with closer bases are one post, m");
    v.Real("back_frame_min_m", g.back_frame_min_m, 0, 5, "two posts this far apart or more (up to back_frame_max_m): the farther is the net frame, m");
    v.Real("back_frame_max_m", g.back_frame_max_m, 0, 5, "see back_frame_min_m, m");
    v.Bool("goal_mouth_rule", g.goal_mouth_rule, "a third post between two a goal's width apart is net or back frame (beyond the paper)");
    v.Real("min_field_under_base", g.min_field_under_base, 0, 1, "share of grass or white 2..5 px under a post's base, at least (0: off; beyond the paper)");
    v.Int("on_robot_margin_px", g.on_robot_margin_px, -1, 100, "a post whose base is above a nearer robot's feet, within this many px sideways, is its body (-1: off)");
    v.Real("robot_height_m", g.robot_height_m, 0.1, 3, "how high a robot's body reaches for that check, m");
    v.Real("robot_half_width_m", g.robot_half_width_m, 0, 1, "half the width of a robot's body at its arms for that check, m");
    v.Real("no_pose_min_length_px", g.no_pose_min_length_px, 1, 2000, "without a pose: shortest post, px");
    v.Real("no_pose_min_above_field", g.no_pose_min_above_field, 0, 1, "without a pose: share of a post outside the field mask, at least (0: off)");
    v.Bool("no_pose_require_crossbar", g.no_pose_require_crossbar, "without a pose: a crossbar must be near the post's top");
    v.Bool("no_pose_bar_test", g.no_pose_bar_test, "without a pose: the bright-bar test, the width from the post's length");
    v.Real("duplicate_distance_px", g.duplicate_distance_px, 0, 500, "without a pose: posts with closer bases are one post, px");
  });
  v.Section("obstacles", "black components inside the field, the own body masked", [&] {
    ObstacleOptions& ob = c.obstacles;
    v.Int("min_area_px", ob.min_area_px, 1, 1000000, "smaller black components are ignored, px");
    v.Real("min_distance_m", ob.min_distance_m, 0, 50, "nearest obstacle distance, m");
    v.Real("max_distance_m", ob.max_distance_m, 0.01, 50, "farthest obstacle distance, m");
    v.Real("cluster_distance_m", ob.cluster_distance_m, 0, 5, "feet closer than this are one robot, m");
    v.Int("touching_feet_px", ob.touching_feet_px, -1, 50, "components whose boxes come this close in the image are one robot, px (-1: off)");
    v.Int("open_px", ob.open_px, 0, 15, "opening kernel against speckle in the black mask (0: off)");
    v.Real("darkness_ratio", ob.darkness_ratio, 0.01, 1, "a component's mean V over the surrounding green's, at most");
    v.Int("surround_min_px", ob.surround_min_px, 1, 1000000, "green pixels needed around a component");
    v.Real("max_white_surround", ob.max_white_surround, 0.01, 1, "components ringed by more white than this are patterns, not feet");
    v.Real("max_width_m", ob.max_width_m, 0.01, 10, "components wider on the ground than this are not robots, m");
    v.Real("min_green_below", ob.min_green_below, 0, 1, "share of green 2..6 px under a component's lowest row (feet stand on grass)");
    v.Real("post_min_height_m", ob.post_min_height_m, 0, 5, "a component this tall (at its foot's distance)... (0: off)");
    v.Real("post_max_width_m", ob.post_max_width_m, 0, 1, "...and at most this wide on the ground is a goal post in its own shade, m (0: off)");
    v.Real("shadow_ratio", ob.shadow_ratio, 0, 0.99, "pixels darker than this fraction of the lit grass around are shadow, not foot (0: off)");
    v.Real("solid_ratio", ob.solid_ratio, 0, 0.99, "a foot's lowest point comes from its pixels above this fraction of the lit grass, opened 3x3 (0: off)");
    v.Real("dark_hall_share", ob.dark_hall_share, 0, 1, "the two shadow rules apply when this share of what is not grass is unlit (0: always)");
    v.Int("dark_hall_v", ob.dark_hall_v, 1, 255, "pixels darker than this V are unlit, for dark_hall_share");
    v.Real("standing_low_m", ob.standing_low_m, 0.01, 2, "lowest of the points checked above a foot for a standing body, m");
    v.Real("standing_high_m", ob.standing_high_m, 0.01, 2, "highest of the points checked above a foot, m");
    v.Real("min_standing_fraction", ob.min_standing_fraction, 0, 1, "share of those points off the green, at least (0: off)");
    v.Bool("skip_balls", ob.skip_balls, "black components inside a ball the ball stage found are its patches");
    v.Real("ball_diameter_m", ob.ball_diameter_m, 0, 0.5, "white at half this height above it and none at 1.5 times: a ball's shadow (0: off)");
    v.Vec3("body_min_m", ob.body.min_m, "own body box, ego frame: lower corner [x, y, z], m");
    v.Vec3("body_max_m", ob.body.max_m, "own body box, ego frame: upper corner [x, y, z], m");
    v.Int("body_dilate_px", ob.body.dilate_px, 0, 50, "grow the own-body mask by this much, px");
  });
}

}  // namespace sv::vision::config_keys
