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
  v.Section("relative_black", "beyond the paper: black's v_max follows the field's brightness in dim light", [&] {
    v.Bool("enabled", c.relative_black.enabled, "lower black.v_max to factor times the field's median V when that is lower");
    v.Real("factor", c.relative_black.factor, 0.05, 1, "of the median V of the green pixels inside the field boundary");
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
    VisitBallOptions(c.ball, v);  // vision/detectors/ball_detector.h: the keys, their ranges and meanings
  });
  v.Section("field_lines", "Canny on V, Hough segments, the V_W/V_G/V_E checks, Algorithms 2 and 3", [&] {
    VisitFieldLineOptions(c.field_lines, v);  // vision/detectors/field_line_detector.h: the keys, their ranges and meanings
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
    VisitGoalPostOptions(c.goal_posts, v);  // vision/detectors/goal_post_options.h: the keys, their ranges and meanings
  });
  v.Section("obstacles", "black components inside the field, the own body masked", [&] {
    VisitObstacleOptions(c.obstacles, v);  // vision/detectors/obstacle_options.h: the keys, their ranges and meanings
  });
}

}  // namespace sv::vision::config_keys
