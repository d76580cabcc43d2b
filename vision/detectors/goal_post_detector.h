#pragma once
// Goal posts (paper, "Goal Detection"): the white mask's vertical and horizontal probabilistic
// Hough segments, merged (one segment per post instead of one per side), then every vertical
// candidate rejected unless its length fits the distance of its base, its base is inside the
// field, its top is above the horizon, and (beyond 2 m) a crossbar segment is near its top; a
// hue-homogeneity check on ten points rejects white robots. Eq. (3) gives the probability.
//
// "Vertical" is the world vertical, not the image's: with a 150 deg lens and a tilted head, posts
// are far from upright in the image, so segments are compared with the direction to the vertical
// vanishing point in the undistorted plane, and merged there, where world lines are straight.
// Without a pose the rules fall back to image space (see GoalPostOptions).
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "vision/detectors/segment_merging.h"
#include "vision/percepts/detections.h"
#include "vision/percepts/frame_context.h"

namespace sv::vision {

struct GoalPostOptions {
  int scale = 2;                        // the white mask is searched at 1/scale resolution (speed); [1, 4]
  int strip_px = 128;                   // Hough runs per vertical strip this wide (full-resolution px); [16, 4096]
  // Beyond the paper: also use the V channel's edges on or next to white pixels (a white post in
  // front of a white wall has no edge in the white mask, only a step in brightness).
  bool value_edges = true;
  double value_canny_low = 25, value_canny_high = 75;  // Canny on V (at 1/scale); 0 < low <= high
  // Beyond the paper: a goal post stands on the goal line, so the ground around its base crosses a
  // painted line; the net's back frame, 0.6 m behind, stands on plain grass. Checked on a ring of
  // base_line_radius_m around the base (with a pose only): some ring points must be brighter than
  // the ring's median by base_line_contrast.
  bool require_line_at_base = true;
  double base_line_radius_m = 0.12;     // > 0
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
  // it). 0 = off; (0, 2] m; [0, 90) deg
  double line_through_min_t = 6;
  double line_through_length_m = 0.5;
  double line_through_min_angle_deg = 30;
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
  double hough_threshold = 12;          // votes (at 1/scale); >= 1
  double hough_min_length_px = 14;      // full-resolution px; > 0
  double hough_max_gap_px = 4;          // full-resolution px; >= 0
  double max_vertical_angle_deg = 12;   // a vertical candidate's angle to the world vertical; (0, 45]
  double min_horizontal_angle_deg = 55; // a crossbar candidate's angle to the world vertical; [45, 90]
  MergeOptions merge{0.02, 6.0};        // Algorithm 3 in the normalized image plane (unitless, deg)
  double min_length_ratio = 0.3;       // of the post's expected visible length (from its base distance); (0, 1]
  double max_length_ratio = 1.35;       // of its full expected length; >= 1
  bool trim_long = true;                // a longer candidate is cut at the expected top (else rejected)
  // The top must reach this fraction of goal_height_m (measured on the vertical through the base),
  // unless the image edge cuts it: a 90 cm robot's white leg column is not a 1.2 m post. [0, 1]
  double min_height_ratio = 0.85;
  double goal_height_m = 1.2;           // crossbar height; > 0
  double goal_width_m = 2.6;            // eq. (3)'s D; > 0
  double max_distance_m = 6.0;          // bases farther are rejected; > 0
  double crossbar_distance_m = 0.0;     // beyond this a crossbar must be near the candidate (paper: 2 m; here at every
                                        // distance: the synthetic halls hold enough white verticals to need it); >= 0
  double crossbar_search_ratio = 0.12;  // crossbar endpoint within this fraction of the post's pixel length of its top
  int base_field_margin_px = 8;         // the base may be this far outside the field mask; [0, 50]
  int base_search_gap_px = 3;           // extend a candidate down the post across gaps up to this (0: off); [0, 50]
  // Beyond the paper (with a pose): a candidate often runs along one edge of its post, and that
  // edge can end above the foot (where the net's ground bar meets it, or in shade). When the white
  // run across the post a fifth of the way up is at most twice a post's width at the first base,
  // the walk down is repeated along the run's middle (shifted at most a post's width) and the
  // lower of the two bases is kept.
  bool recentre_base = true;
  // Beyond the paper: a post ends where its axis meets grass. Walking down the (extended) candidate,
  // the first run of grass_on_axis_px rows that are grass across +-grass_half_width_px of the axis
  // puts the base just above it: a candidate at 4-5 m that ran on down the goal line and the next
  // line, across the grass between them, is cut back to the post. The window is wider than the
  // axis because a candidate is straight and a post seen through the 150 deg lens is curved: near
  // the image's side its lower end leaves a candidate's line for the grass beside it.
  // [0, 50] px (0 = off); [0, 20] px
  int grass_on_axis_px = 3;
  int grass_half_width_px = 3;
  // Beyond the paper (with a pose): extend it up the post as well, at most to the top of a post
  // standing at its base; the length, height, hue and bar tests see the extended candidate.
  bool extend_up = true;
  int extend_max_saturation = 80;       // ...through white pixels, or unsaturated ones this bright at most S; [0, 255]
  int hue_points = 10;                  // points of the hue-homogeneity check; [1, 50]
  int hue_window_px = 3;                // half-size of the window around each (at most; it follows the post's width); [1, 10]
  double post_diameter_m = 0.1;         // for the expected width of a post in the image; > 0
  int hue_saturation_min = 70;          // a window's mean colour this saturated, or pixels twice this, are coloured; [0, 255]
  int hue_value_min = 60;               // ... if at least this bright (dark pixels' hue is noise); [0, 255]
  double hue_coloured_fraction = 0.3;   // a window with more coloured pixels than this is a "change"; (0, 1]
  int max_hue_changes = 3;              // candidates with more changing points are rejected; >= 0
  // Beyond the paper (with a pose; without one see no_pose_bar_test): a post is a bright bar as
  // wide as a post at its distance.
  // At least this share of ten points along the candidate must show one (V inside it bar_contrast
  // above V just outside on both sides); a net's thin grey back frame, a board's edge and a
  // robot's torso do not. [0, 1]; 0 = off
  double min_bar_fraction = 0.3;
  int bar_contrast = 14;                // V levels; [0, 255]
  double duplicate_distance_m = 0.3;    // posts whose bases are closer are one post (the longer kept); >= 0
  // Beyond the paper: the net's back frame stands goal_depth (0.6 m) behind each post. Of two posts
  // this far apart on the ground, the one farther from the robot is the frame (the robot is on the
  // field, in front of the goal). The window allows for the frame's base, hidden behind the net's
  // ground bar, being found 0.45 m off (0.96 m seen). The window starts where duplicates end (two finds of one
  // post 0.3-0.4 m apart were otherwise both kept). [0, back_frame_max_m], and back_frame_max_m >= that
  double back_frame_min_m = 0.3, back_frame_max_m = 1.05;
  // Beyond the paper: with two posts about goal_width_m apart (within 25 %), a third post between
  // them (and within back_frame_max_m + 0.5 m of the line joining them) is the net or the back
  // frame.
  bool goal_mouth_rule = true;
  // Beyond the paper: the share of grass or white 2..5 px under the base, at least (a white robot's
  // body ends on its grey legs). [0, 1]; 0 = off
  double min_field_under_base = 0.5;
  // Beyond the paper, checked once the obstacles are known (DropPostsOnRobots): a post whose base
  // lies on the body of a robot nearer than it (the image of the vertical from the robot's feet up
  // to robot_height_m, as wide as its feet plus this margin or as its arms, robot_half_width_m to
  // each side, whichever is wider) is that robot's white body, or a post
  // hidden down to the robot's top whose base is then wrong too; a post whose base lies in the
  // robot's box (its black feet) widened by the margin, whatever their distances, is its white
  // leg. >= 0; -1 = off
  int on_robot_margin_px = 10;
  double robot_height_m = 0.9;          // > 0
  double robot_half_width_m = 0.2;      // the body's half width at shoulders and arms (wider than the feet); >= 0
  // Frames without a pose (foreign images): vertical means the image's, the length test is a
  // minimum pixel length, the top must lie above the field boundary, at least
  // no_pose_min_above_field of the candidate must lie outside the field mask (a post rises above
  // the field's edge; a painted line lies inside it), a crossbar must be near the top at every
  // distance, and bases closer than duplicate_distance_px are one post.
  double no_pose_min_length_px = 30;    // > 0
  double no_pose_min_above_field = 0.5; // share of ten points along it; [0, 1], 0 = off
  bool no_pose_require_crossbar = true; // a crossbar endpoint near the top (within crossbar_search_ratio of the length)
  // ...and the bright-bar test (min_bar_fraction) with the post's width taken as its pixel length
  // times post_diameter_m / goal_height_m: a board's or banner's edge is bright on one side only.
  bool no_pose_bar_test = true;
  double duplicate_distance_px = 20;    // >= 0
  bool Check(std::string* why = nullptr) const;
};

struct GoalPostResult {
  std::vector<GoalPostDetection> posts;
  int vertical_candidates = 0, horizontal_candidates = 0;  // after merging
  // Why each rejected vertical candidate was rejected (for tuning panels and tests).
  struct Rejection {
    Eigen::Vector2d bottom_px{0, 0}, top_px{0, 0};
    std::string reason;  // "base outside the field", "too short for its distance", ...
  };
  std::vector<Rejection> rejected;
};

// The paper's hue-homogeneity test at one point: does the (2r+1)^2 window around p show colour (a
// white robot's coloured parts) rather than a white post? Yes when the window's mean colour is at
// least hue_saturation_min saturated (the mean colour, so that sensor noise, which saturates
// single grey pixels in dim light, averages out), when more than hue_coloured_fraction of it is
// strongly coloured (S >= 2 hue_saturation_min), or when two strongly coloured pixels differ in
// hue by more than 20. Pixels darker than hue_value_min do not count. bgr CV_8UC3, planes its HSV.
bool WindowShowsColour(const cv::Mat& bgr, const std::array<cv::Mat, 3>& hsv_planes, const cv::Point& p, int r,
                       const GoalPostOptions& options);

// The base of a post from a candidate's lower end `bottom_px` (top at `top_px`; pixels): the walk
// down the candidate's line while the post continues (white, or unsaturated and about as bright as
// the candidate; gaps up to base_search_gap_px). A candidate often lies on one edge of its post,
// and an edge stops early where the net's ground bar meets it or it is in shade: with
// recentre_base, and the post's width in pixels at the first base known (`width_px_at`; nullopt or
// an empty function: unknown, as without a pose), the walk is repeated down the middle of the white
// run across the post a fifth of the way up (moved at most one width, the run at most twice a
// width) and the lower of the two bases kept.
Eigen::Vector2d WalkToPostBase(const cv::Mat& white, const cv::Mat& value, const cv::Mat& saturation, const Eigen::Vector2d& bottom_px,
                               const Eigen::Vector2d& top_px, const std::function<std::optional<double>(const Eigen::Vector2d&)>& width_px_at,
                               const GoalPostOptions& options);

// Where a post seen from `top` to `base` (pixels) meets grass (`green`: CV_8UC1, non-zero = grass):
// walking from top to base, the first run of `run` points at which the row is grass from
// half_width px left to half_width px right of the line ends the post just above the run
// (nothing green stands in front of a post's middle; past such a run a candidate ran on down a
// painted line on the ground). nullopt when there is no such run, or when it starts within 4 px
// of the top.
std::optional<Eigen::Vector2d> EndAtGrass(const cv::Mat& green, const Eigen::Vector2d& top, const Eigen::Vector2d& base, int run,
                                          int half_width);

// Reads ctx.white_relative_mask (ctx.white_mask when it is empty), ctx.planes, ctx.field_mask, ctx.projection.
GoalPostResult DetectGoalPosts(const FrameContext& ctx, const GoalPostOptions& options);

// After the obstacle stage (posed frames only): drops the posts that stand on a robot (see
// GoalPostOptions::on_robot_margin_px) and recomputes eq. (3) for the rest. Returns how many went.
int DropPostsOnRobots(std::vector<GoalPostDetection>& posts, const std::vector<ObstacleDetection>& robots,
                      const Projection& projection, const GoalPostOptions& options);

}  // namespace sv::vision
