#pragma once
// The goal-post detector's options, nested by stage (goal_post_detector.h: candidates -> base ->
// the posed or the no-pose rule chain -> the set filters), and their one key table:
// VisitGoalPostOptions lists every field with its config key, range and meaning. The pipeline
// config's reader, writer and parameter list (vision/pipeline/pipeline_config_keys.h) and
// GoalPostOptions::Check all go through it, so a range is stated once. The keys are those of the
// config file's goal_posts section (flat: they predate the nesting).
#include <string>

#include "vision/detectors/segment_merging.h"

namespace sv::vision {

// Candidates: Hough segments of the white mask (posts and crossbars) and of the locally bright
// mask (crossbars only), in strips, at 1/scale resolution, sorted by their angle to the world
// vertical (the image's without a pose) and merged in the normalized plane.
struct GoalPostCandidateOptions {
  int scale = 2;                        // the white mask is searched at 1/scale resolution (speed); [1, 4]
  int strip_px = 128;                   // Hough runs per vertical strip this wide (full-resolution px); [16, 4096]
  // Beyond the paper: also use the V channel's edges on or next to white pixels (a white post in
  // front of a white wall has no edge in the white mask, only a step in brightness).
  bool value_edges = true;
  double value_canny_low = 25, value_canny_high = 75;  // Canny on V (at 1/scale); [1, 1000], low <= high
  double hough_threshold = 12;          // votes (at 1/scale); [1, 1000]
  double hough_min_length_px = 14;      // full-resolution px; [1, 2000]
  double hough_max_gap_px = 4;          // full-resolution px; [0, 100]
  double max_vertical_angle_deg = 12;   // a vertical candidate's angle to the world vertical; [0.1, 45]
  double min_horizontal_angle_deg = 55; // a crossbar candidate's angle to the world vertical; [45, 90]
  MergeOptions merge{0.02, 6.0};        // Algorithm 3 in the normalized image plane (unitless [1e-4, 1], deg [0.1, 90])
  // Beyond the paper: crossbar candidates also come from the pixels brighter, by
  // crossbar_local_contrast, than the mean V of the crossbar_local_window_px square around them,
  // unsaturated (S <= crossbar_local_max_saturation) and not dark (V >= crossbar_local_min_value).
  // In dim light or a dark corner of the image a crossbar is grey, below the white range, and in
  // poor light a grey wall behind it is as "white" as it is; against its surroundings it is bright.
  // These segments only ever serve as crossbars (the crossbar rules), never as posts. With the
  // camera lower than the crossbar only the rows down to the horizon are searched (a crossbar is
  // above it); without a pose, down to the field's far edge (the lowest point of its top edge over
  // the region). (Without a pose they once let the looser "near the top" test take the real
  // images' clutter for crossbars; since posts without a pose must be bright bars, they find more
  // real posts at the same precision: docs/pipeline.md.) 0 = off.
  int crossbar_local_contrast = 10;         // V levels; [0, 255]
  int crossbar_local_window_px = 61;        // full-resolution px; [3, 1001]
  int crossbar_local_max_saturation = 70;   // [0, 255]
  int crossbar_local_min_value = 40;        // [0, 255]
};

// The base: where a vertical candidate's post meets the ground (WalkToPostBase, EndAtGrass), and
// whether it is on the field.
struct GoalPostBaseOptions {
  int base_field_margin_px = 8;         // the base may be this far outside the field mask; [0, 50]
  int base_search_gap_px = 3;           // extend a candidate down the post across gaps up to this (0: off); [0, 50]
  // Beyond the paper (with a pose): a candidate often runs along one edge of its post, and that
  // edge can end above the foot (where the net's ground bar meets it, or in shade). When the white
  // run across the post a fifth of the way up is at most twice a post's width at the first base,
  // the walk down is repeated along the run's middle (shifted at most a post's width) and the
  // lower of the two bases is kept.
  bool recentre_base = true;
  int extend_max_saturation = 80;       // the walks go through white pixels, or unsaturated ones this bright at most S; [0, 255]
  // Beyond the paper: a post ends where its axis meets grass. Walking down the (extended) candidate,
  // the first run of grass_on_axis_px rows that are grass across +-grass_half_width_px of the axis
  // puts the base just above it: a candidate at 4-5 m that ran on down the goal line and the next
  // line, across the grass between them, is cut back to the post. The window is wider than the
  // axis because a candidate is straight and a post seen through the 150 deg lens is curved: near
  // the image's side its lower end leaves a candidate's line for the grass beside it.
  // [0, 50] px (0 = off); [0, 20] px
  int grass_on_axis_px = 3;
  int grass_half_width_px = 3;
};

// The rules with a pose (PosedPostRules in goal_posts/post_rules.h), in metres and on the ground.
struct GoalPostPosedRuleOptions {
  double min_length_ratio = 0.3;        // of the post's expected visible length (from its base distance); [0.01, 1]
  double max_length_ratio = 1.35;       // of its full expected length; [1, 10]
  bool trim_long = true;                // a longer candidate is cut at the expected top (else rejected)
  // Beyond the paper: extend the candidate up the post as well, at most to the top of a post
  // standing at its base (through what GoalPostBaseOptions::extend_max_saturation lets through);
  // the length, height, hue and bar tests see the extended candidate.
  bool extend_up = true;
  // The top must reach this fraction of goal_height_m (measured on the vertical through the base),
  // unless the image edge cuts it: a 90 cm robot's white leg column is not a 1.2 m post. [0, 1]
  double min_height_ratio = 0.85;
  double crossbar_distance_m = 0.0;     // beyond this a crossbar must be near the candidate (paper: 2 m; here at every
                                        // distance: the synthetic halls hold enough white verticals to need it); [0, 50]
  // Beyond the paper: a goal post stands on the goal line, so the ground around its base crosses a
  // painted line; the net's back frame, 0.6 m behind, stands on plain grass. Checked on a ring of
  // base_line_radius_m around the base: some ring points must be brighter than the ring's median
  // by base_line_contrast.
  bool require_line_at_base = true;
  double base_line_radius_m = 0.12;     // [0.01, 1]
  int base_line_contrast = 12;          // V levels; [0, 255]
  // In poor light the goal line is too faint for that on a ring of single pixels, yet long enough
  // for the field-line stage: where one of its lines (ctx.field_lines_m) passes within
  // base_on_found_line_m of the base, found_line_contrast suffices. [0, 1] m (0 = off); [0, 255]
  double base_on_found_line_m = 0.2;
  int found_line_contrast = 6;
  // Or a straight line runs through the base across the line of sight (LineThroughBase: the t
  // statistic of its V over the grass beside it, along line_through_length_m on each side, at
  // least line_through_min_t; directions within line_through_min_angle_deg of the line of sight
  // are not tried, for a field line running away from the camera looks like a post standing on
  // it). [0, 1000] (0 = off); [0.01, 2] m; [0, 89.9] deg
  double line_through_min_t = 6;
  double line_through_length_m = 0.5;
  double line_through_min_angle_deg = 30;
  // Beyond the paper: both base tests read the field-line stage's channel (ctx.line_channel, V
  // plus the weighted drop in S: FieldLineOptions::saturation_weight) instead of V, so that a goal
  // line barely brighter than the grass but far paler counts; off, or without that channel: V.
  bool base_line_on_line_channel = true;
  // Beyond the paper: the share of grass or white 2..5 px under the base, at least (a white robot's
  // body ends on its grey legs). [0, 1]; 0 = off
  double min_field_under_base = 0.5;
};

// What a post looks like, checked by both chains: its crossbar, the paper's hue homogeneity and
// the bright bar.
struct GoalPostAppearanceOptions {
  double crossbar_search_ratio = 0.12;  // crossbar endpoint within this fraction of the post's pixel length of its top; [0.01, 5]
  int hue_points = 10;                  // points of the hue-homogeneity check; [1, 50]
  int hue_window_px = 3;                // half-size of the window around each (at most; it follows the post's width); [1, 10]
  int hue_saturation_min = 70;          // a window's mean colour this saturated, or pixels twice this, are coloured; [0, 255]
  int hue_value_min = 60;               // ... if at least this bright (dark pixels' hue is noise); [0, 255]
  double hue_coloured_fraction = 0.3;   // a window with more coloured pixels than this is a "change"; [0.001, 1]
  int max_hue_changes = 3;              // candidates with more changing points are rejected; [0, 50]
  // Beyond the paper (with a pose; without one see GoalPostImageRuleOptions::no_pose_bar_test): a
  // post is a bright bar as wide as a post at its distance. At least this share of ten points
  // along the candidate must show one (V inside it bar_contrast above V just outside on both
  // sides); a net's thin grey back frame, a board's edge and a robot's torso do not. [0, 1]; 0 = off
  double min_bar_fraction = 0.3;
  int bar_contrast = 14;                // V levels; [0, 255]
};

// Frames without a pose (foreign images; ImagePostRules in goal_posts/post_rules.h): vertical
// means the image's, the length test is a minimum pixel length, the top must lie above the field
// boundary, at least no_pose_min_above_field of the candidate must lie outside the field mask (a
// post rises above the field's edge; a painted line lies inside it), and a crossbar must be near
// the top at every distance.
struct GoalPostImageRuleOptions {
  double no_pose_min_length_px = 30;    // [1, 2000]
  double no_pose_min_above_field = 0.5; // share of ten points along it; [0, 1], 0 = off
  bool no_pose_require_crossbar = true; // a crossbar endpoint near the top (within crossbar_search_ratio of the length)
  // ...and the bright-bar test (min_bar_fraction) with the post's width taken as its pixel length
  // times post_diameter_m / goal_height_m: a board's or banner's edge is bright on one side only.
  bool no_pose_bar_test = true;
  // Beyond the paper: what a goal post is, where the image alone must tell (docs/pipeline.md,
  // "Frames without a pose"). Its base stands on the field boundary or inside the field: not above
  // the field polygon's top edge at its column by more than no_pose_base_tolerance of its length
  // (base_in_field lets the base lie base_field_margin_px outside the mask in any direction;
  // white verticals in the hall end above the field's edge). [0, 1]
  bool no_pose_base_on_field = false;
  double no_pose_base_tolerance = 0.1;
  // It is part of a goal (the rule crossbar_bar_or_partner): it meets its crossbar, or it has a
  // partner post; with both switches on either suffices (a post whose partner is hidden or out of
  // the image still meets its crossbar; a crossbar lost against a white wall still spans to the
  // partner), with one on that one is needed.
  // It meets its crossbar: from its top a bright bar as thick as the post (its length times
  // post_diameter_m / goal_height_m) runs along a crossbar candidate that ends there
  // (crossbar_at_top), over no_pose_min_crossbar_ratio of the post's length (the bright-bar test,
  // min_bar_fraction of ten points): a wall's or a board's top edge, the face of a screen below it,
  // or a fence's thin rail is no such bar. A goal's crossbar is about goal_width_m / goal_height_m
  // times a post's length in the image seen head on, foreshortened seen from the side: 0.5 keeps
  // views up to about 75 deg from head on. [0.05, 3]
  bool no_pose_crossbar_bar = true;
  double no_pose_min_crossbar_ratio = 0.5;
  // It has a partner: another candidate that passed the rules before this one, standing at the
  // goal's width (GoalPartners). With a pinhole camera whose height is at most
  // no_pose_partner_camera_ratio times the crossbar's (humanoid and MSL robots), two posts of one
  // goal seen from in front of it satisfy: the nearer is at most no_pose_partner_max_length_ratio
  // times as long (the far one's distance over the near one's: 1 + goal width / nearest distance;
  // 3 for a 2-2.6 m goal from 1 m); their bases are at most (goal_width_m / goal_height_m) times
  // the longer's length apart across the image (a goal's width at the nearer post's distance), and
  // two post widths at least; their base rows differ by at most camera ratio times the length
  // difference (rows below the horizon go as camera height over distance, lengths as goal height
  // over distance); the two bounds widened by no_pose_partner_tolerance of the longer length (lens,
  // tilt, roll). [1, 10]; [0, 10]; [0, 1]
  bool no_pose_require_partner = true;
  double no_pose_partner_max_length_ratio = 3.0;
  double no_pose_partner_camera_ratio = 1.0;
  double no_pose_partner_tolerance = 0.3;
  // A post between two partners (its base at 0.1-0.9 of the way across) that is shorter than the
  // length interpolated between theirs by more than a tenth stands behind the goal's line, inside
  // the goal: the net's pole, the back frame, something beyond the goal (a set filter).
  bool no_pose_goal_mouth_rule = true;
  // A goal shows two posts: three or more of about one length (within 25 % of each other), with
  // bases on about one row (within a quarter of their length) and about evenly spaced (each gap
  // within 0.75-1.33 of the next) are a fence's or a railing's uprights, not posts (a set filter).
  bool no_pose_fence_rule = true;
};

// The set filters, over the posts that passed their chain: duplicates, the net's back frame, the
// goal's mouth, and (after the obstacle stage, DropPostsOnRobots) posts standing on a robot.
struct GoalPostSetFilterOptions {
  double duplicate_distance_m = 0.3;    // posts whose bases are closer are one post (the longer kept); [0, 5]
  double duplicate_distance_px = 20;    // without a pose: the same in the image, px; [0, 500]
  // Beyond the paper: the net's back frame stands goal_depth (0.6 m) behind each post. Of two posts
  // this far apart on the ground, the one farther from the robot is the frame (the robot is on the
  // field, in front of the goal). The window allows for the frame's base, hidden behind the net's
  // ground bar, being found 0.45 m off (0.96 m seen). The window starts where duplicates end (two finds of one
  // post 0.3-0.4 m apart were otherwise both kept). [0, 5] m each, back_frame_min_m <= back_frame_max_m
  double back_frame_min_m = 0.3, back_frame_max_m = 1.05;
  // Beyond the paper: with two posts about goal_width_m apart (within 25 %), a third post between
  // them (and within back_frame_max_m + 0.5 m of the line joining them) is the net or the back
  // frame.
  bool goal_mouth_rule = true;
  // Beyond the paper, checked once the obstacles are known (DropPostsOnRobots): a post whose base
  // lies on the body of a robot nearer than it (the image of the vertical from the robot's feet up
  // to robot_height_m, as wide as its feet plus this margin or as its arms, robot_half_width_m to
  // each side, whichever is wider) is that robot's white body, or a post
  // hidden down to the robot's top whose base is then wrong too; a post whose base lies in the
  // robot's box (its black feet) widened by the margin, whatever their distances, is its white
  // leg. [-1, 100] px; -1 = off
  int on_robot_margin_px = 10;
  double robot_height_m = 0.9;          // [0.1, 3]
  double robot_half_width_m = 0.2;      // the body's half width at shoulders and arms (wider than the feet); [0, 1]
};

struct GoalPostOptions {
  // The goal, which every stage measures against.
  double goal_height_m = 1.2;           // crossbar height; [0.1, 5]
  double goal_width_m = 2.6;            // eq. (3)'s D; [0.1, 20]
  double post_diameter_m = 0.1;         // for the expected width of a post in the image; [0.001, 1]
  double max_distance_m = 6.0;          // bases farther are rejected; [0.1, 50]
  GoalPostCandidateOptions candidates;
  GoalPostBaseOptions base;
  GoalPostPosedRuleOptions posed_rules;
  GoalPostAppearanceOptions appearance;
  GoalPostImageRuleOptions image_rules;
  GoalPostSetFilterOptions set_filters;
  // Every field in VisitGoalPostOptions's range, value_canny_low <= value_canny_high,
  // back_frame_min_m <= back_frame_max_m, merge.Check(); `why` names the first bad field.
  bool Check(std::string* why = nullptr) const;
};

// Every option with its config key, range and meaning, in the config file's order: calls
// v.Int(key, field, lo, hi, doc), v.Real(key, field, lo, hi, doc) and v.Bool(key, field, doc) on
// the fields of `g` (GoalPostOptions, const or not). Ranges are closed intervals.
template <typename G, typename V>
void VisitGoalPostOptions(G& g, V& v) {
  auto& c = g.candidates;
  auto& b = g.base;
  auto& p = g.posed_rules;
  auto& a = g.appearance;
  auto& i = g.image_rules;
  auto& s = g.set_filters;
  v.Int("scale", c.scale, 1, 4, "the white mask is searched at 1/scale resolution");
  v.Int("strip_px", c.strip_px, 16, 4096, "Hough runs per vertical strip this wide, full-resolution px");
  v.Bool("value_edges", c.value_edges, "also use V-channel edges next to white pixels (beyond the paper)");
  v.Real("value_canny_low", c.value_canny_low, 1, 1000, "Canny on V for the posts: low threshold");
  v.Real("value_canny_high", c.value_canny_high, 1, 1000, "Canny on V for the posts: high threshold");
  v.Bool("require_line_at_base", p.require_line_at_base, "a post's base stands on a painted line (beyond the paper)");
  v.Real("base_line_radius_m", p.base_line_radius_m, 0.01, 1, "ring around the base searched for that line, m");
  v.Int("base_line_contrast", p.base_line_contrast, 0, 255, "the line's V over the ring's median, at least");
  v.Real("base_on_found_line_m", p.base_on_found_line_m, 0, 1, "a found field line this close to the base, m (0: off)...");
  v.Int("found_line_contrast", p.found_line_contrast, 0, 255, "...lets this much contrast on the ring do");
  v.Real("line_through_min_t", p.line_through_min_t, 0, 1000, "or a straight line through the base this sure (t statistic; 0: off)");
  v.Real("line_through_length_m", p.line_through_length_m, 0.01, 2, "that line looked for this far on each side of the post, m");
  v.Real("line_through_min_angle_deg", p.line_through_min_angle_deg, 0, 89.9, "that line at least this far from the line of sight, deg");
  v.Bool("base_line_on_line_channel", p.base_line_on_line_channel, "both base-line tests read the line stage's channel, not V (beyond the paper)");
  v.Real("hough_threshold", c.hough_threshold, 1, 1000, "HoughLinesP accumulator votes (at 1/scale)");
  v.Real("hough_min_length_px", c.hough_min_length_px, 1, 2000, "shortest Hough segment, full-resolution px");
  v.Real("hough_max_gap_px", c.hough_max_gap_px, 0, 100, "largest gap bridged within a segment, px");
  v.Real("max_vertical_angle_deg", c.max_vertical_angle_deg, 0.1, 45, "vertical candidates: angle to the world vertical, deg");
  v.Real("min_horizontal_angle_deg", c.min_horizontal_angle_deg, 45, 90, "crossbar candidates: angle to the world vertical, deg");
  v.Real("merge_max_distance", c.merge.max_distance, 1e-4, 1, "Algorithm 3 in the normalized image plane: distance (unitless)");
  v.Real("merge_max_angle_deg", c.merge.max_angle_deg, 0.1, 90, "Algorithm 3 in the normalized image plane: angle, deg");
  v.Real("min_length_ratio", p.min_length_ratio, 0.01, 1, "shortest post, as a fraction of its expected visible length");
  v.Real("max_length_ratio", p.max_length_ratio, 1, 10, "longest post, as a multiple of its expected length");
  v.Bool("trim_long", p.trim_long, "a longer candidate is cut at the expected top instead of rejected");
  v.Real("min_height_ratio", p.min_height_ratio, 0, 1, "a post's top reaches this fraction of goal_height_m (unless cut by the image edge)");
  v.Real("goal_height_m", g.goal_height_m, 0.1, 5, "crossbar height, m");
  v.Real("goal_width_m", g.goal_width_m, 0.1, 20, "distance between the posts (eq. 3's D), m");
  v.Real("max_distance_m", g.max_distance_m, 0.1, 50, "farther bases are rejected, m");
  v.Real("crossbar_distance_m", p.crossbar_distance_m, 0, 50, "beyond this a crossbar must be near the post's top, m (paper: 2)");
  v.Real("crossbar_search_ratio", a.crossbar_search_ratio, 0.01, 5, "crossbar search radius, fraction of the post's pixel length");
  v.Int("base_field_margin_px", b.base_field_margin_px, 0, 50, "the base may be this far outside the field mask, px");
  v.Int("base_search_gap_px", b.base_search_gap_px, 0, 50, "extend candidates down the post across gaps up to this, px (0: off)");
  v.Bool("recentre_base", b.recentre_base, "also walk down the middle of the post's white run, keep the lower base (with a pose)");
  v.Bool("extend_up", p.extend_up, "also extend candidates up the post, at most to a post's top (with a pose)");
  v.Int("extend_max_saturation", b.extend_max_saturation, 0, 255, "...through white, or unsaturated bright pixels up to this S");
  v.Int("grass_on_axis_px", b.grass_on_axis_px, 0, 50, "a run of this many grass px on a candidate's axis ends the post above it (0 = off)");
  v.Int("grass_half_width_px", b.grass_half_width_px, 0, 20, "...grass across this many px each side of the axis");
  v.Int("crossbar_local_contrast", c.crossbar_local_contrast, 0, 255, "crossbars also from pixels this much brighter than their window's mean V (0 = off)");
  v.Int("crossbar_local_window_px", c.crossbar_local_window_px, 3, 1001, "that window's side, full-resolution px");
  v.Int("crossbar_local_max_saturation", c.crossbar_local_max_saturation, 0, 255, "...and at most this saturated");
  v.Int("crossbar_local_min_value", c.crossbar_local_min_value, 0, 255, "...and at least this bright (V)");
  v.Int("hue_points", a.hue_points, 1, 50, "points of the hue-homogeneity check (paper: 10)");
  v.Int("hue_window_px", a.hue_window_px, 1, 10, "half-size of the window around each point (at most), px");
  v.Real("post_diameter_m", g.post_diameter_m, 0.001, 1, "post diameter, for its expected width in the image, m");
  v.Int("hue_saturation_min", a.hue_saturation_min, 0, 255, "a window whose mean colour is this saturated, or whose pixels are twice this, shows colour");
  v.Int("hue_value_min", a.hue_value_min, 0, 255, "... if at least this bright (dark pixels' hue is noise)");
  v.Real("hue_coloured_fraction", a.hue_coloured_fraction, 0.001, 1, "a window with more coloured pixels than this changes hue");
  v.Int("max_hue_changes", a.max_hue_changes, 0, 50, "candidates with more changing points are rejected");
  v.Real("min_bar_fraction", a.min_bar_fraction, 0, 1, "share of ten points along a post showing a bright bar as wide as a post, at least (0: off)");
  v.Int("bar_contrast", a.bar_contrast, 0, 255, "V inside that bar over V just outside it, at least");
  v.Real("duplicate_distance_m", s.duplicate_distance_m, 0, 5, "posts with closer bases are one post, m");
  v.Real("back_frame_min_m", s.back_frame_min_m, 0, 5, "two posts this far apart or more (up to back_frame_max_m): the farther is the net frame, m");
  v.Real("back_frame_max_m", s.back_frame_max_m, 0, 5, "see back_frame_min_m, m");
  v.Bool("goal_mouth_rule", s.goal_mouth_rule, "a third post between two a goal's width apart is net or back frame (beyond the paper)");
  v.Real("min_field_under_base", p.min_field_under_base, 0, 1, "share of grass or white 2..5 px under a post's base, at least (0: off; beyond the paper)");
  v.Int("on_robot_margin_px", s.on_robot_margin_px, -1, 100, "a post whose base is above a nearer robot's feet, within this many px sideways, is its body (-1: off)");
  v.Real("robot_height_m", s.robot_height_m, 0.1, 3, "how high a robot's body reaches for that check, m");
  v.Real("robot_half_width_m", s.robot_half_width_m, 0, 1, "half the width of a robot's body at its arms for that check, m");
  v.Real("no_pose_min_length_px", i.no_pose_min_length_px, 1, 2000, "without a pose: shortest post, px");
  v.Real("no_pose_min_above_field", i.no_pose_min_above_field, 0, 1, "without a pose: share of a post outside the field mask, at least (0: off)");
  v.Bool("no_pose_require_crossbar", i.no_pose_require_crossbar, "without a pose: a crossbar must be near the post's top");
  v.Bool("no_pose_bar_test", i.no_pose_bar_test, "without a pose: the bright-bar test, the width from the post's length");
  v.Real("duplicate_distance_px", s.duplicate_distance_px, 0, 500, "without a pose: posts with closer bases are one post, px");
  v.Bool("no_pose_base_on_field", i.no_pose_base_on_field, "without a pose: a post's base is not above the field's top edge (beyond the paper)");
  v.Real("no_pose_base_tolerance", i.no_pose_base_tolerance, 0, 1, "...by more than this fraction of its length");
  v.Bool("no_pose_crossbar_bar", i.no_pose_crossbar_bar, "without a pose: the crossbar at a post's top is a bright bar as thick as the post (beyond the paper)");
  v.Real("no_pose_min_crossbar_ratio", i.no_pose_min_crossbar_ratio, 0.05, 3, "...over this fraction of the post's length");
  v.Bool("no_pose_require_partner", i.no_pose_require_partner, "without a pose: a post has a partner at the goal's width (beyond the paper)");
  v.Real("no_pose_partner_max_length_ratio", i.no_pose_partner_max_length_ratio, 1, 10, "...at most this many times as long, or as short");
  v.Real("no_pose_partner_camera_ratio", i.no_pose_partner_camera_ratio, 0, 10, "...the camera's height over the crossbar's, at most (base rows)");
  v.Real("no_pose_partner_tolerance", i.no_pose_partner_tolerance, 0, 1, "...the bounds widened by this fraction of the longer post's length");
  v.Bool("no_pose_goal_mouth_rule", i.no_pose_goal_mouth_rule, "without a pose: a shorter post between two partners is inside the goal (beyond the paper)");
  v.Bool("no_pose_fence_rule", i.no_pose_fence_rule, "without a pose: three or more evenly spaced verticals of one length are a fence (beyond the paper)");
}

}  // namespace sv::vision
