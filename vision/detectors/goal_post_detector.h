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
// Without a pose the rules fall back to image space (see GoalPostImageRuleOptions).
//
// The stages, each in vision/detectors/goal_posts/: candidates.h (Hough segments, sorted and
// merged), base.h (each vertical candidate walked down to its base), post_rules.h (the posed or the
// no-pose rule chain, a table of named predicates whose failures are the rejection reasons),
// set_filters.h (duplicates, back frames, goal mouths, eq. (3)). Options nest the same way
// (goal_post_options.h).
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "vision/detectors/goal_post_options.h"
#include "vision/percepts/detections.h"
#include "vision/percepts/frame_context.h"

namespace sv::vision {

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

// Reads ctx.white_relative_mask (ctx.white_mask when it is empty), ctx.planes, ctx.field_mask, ctx.projection,
// and what the field-line stage left: ctx.field_lines_m and ctx.line_channel (the base tests).
GoalPostResult DetectGoalPosts(const FrameContext& ctx, const GoalPostOptions& options);

// After the obstacle stage (posed frames only): drops the posts that stand on a robot (see
// GoalPostSetFilterOptions::on_robot_margin_px) and recomputes eq. (3) for the rest. Returns how many went.
int DropPostsOnRobots(std::vector<GoalPostDetection>& posts, const std::vector<ObstacleDetection>& robots,
                      const Projection& projection, const GoalPostOptions& options);

}  // namespace sv::vision
