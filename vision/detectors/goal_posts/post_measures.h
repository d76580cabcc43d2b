#pragma once
// What the goal-post rules measure on a candidate (goal_post_detector.h): its width in the image,
// the bright bar, the painted line at or through its base, a crossbar near its top, and where the
// post's middle is. Pure functions of the frame's planes and masks; private to the detector and
// its tests.
#include <optional>
#include <utility>
#include <vector>

#include <opencv2/core/mat.hpp>

#include "vision/detectors/goal_post_options.h"
#include "vision/percepts/frame_context.h"

namespace sv::vision::goal_posts {


// Ten points along base..top (the middles of ten equal pieces): at how many of those `test` can
// judge (it returns nullopt where it cannot) it holds.
struct Tally {
  int held = 0, seen = 0;
};
template <typename Test>
Tally TallyAlong(const Eigen::Vector2d& base_px, const Eigen::Vector2d& top_px, Test&& test) {
  Tally t;
  for (int k = 0; k < 10; ++k) {
    const std::optional<bool> r = test(Eigen::Vector2d(base_px + (top_px - base_px) * ((k + 0.5) / 10.0)));
    if (!r) continue;
    ++t.seen;
    t.held += *r;
  }
  return t;
}

// The width in the image of a post standing at base_m: across the view ray, through the lens (at
// the image's edge the 150 deg lens shows it much narrower than fx * diameter / distance).
double PostWidthPx(const Projection& proj, const Eigen::Vector2d& base_m, double diameter_m);

// The share of ten points along base..top where the image across the candidate shows a bright bar
// as wide as the post: some centre within +-width of the line whose V, there and at +-(width/2 - 1),
// is at least `contrast` above V at +-(width/2 + 2) on both sides. A net's thin grey back frame, a
// board's edge (bright on one side only) and a robot's torso (far wider) are no such bar.
double BarFraction(const cv::Mat& value, const Camera& cam, const Eigen::Vector2d& base_px, const Eigen::Vector2d& top_px,
                   double width_px, int contrast);

// What both base tests read: ctx.line_channel where base_line_on_line_channel and it exists, else V.
const cv::Mat& BaseLineChannel(const FrameContext& ctx, const GoalPostOptions& o);

// How clearly a painted line crosses the ground ring around a post's base: the second brightest
// ring point's value (BaseLineChannel) over the ring's median (the line crosses the ring twice,
// beside the post); -1 when too little of the ring is field.
int LineAtBase(const FrameContext& ctx, const Eigen::Vector2d& base_m, const Eigen::Vector2d& base_px,
                const Eigen::Vector2d& top_px, double width_px, const GoalPostOptions& o);

// How surely a straight painted line runs through a post's base, across the line of sight: the
// largest t statistic, over directions at least line_through_min_angle_deg from the line of sight
// and offsets of up to 5 cm, of "the value on the line minus the value 0.12 m to either side"
// (BaseLineChannel; the smaller of the two, per sample) along line_through_length_m on each side
// of the post. A far goal line is one pixel high and a few levels over noisy grass: single pixels
// on a ring rarely show it, up to 64 along it do. Samples off the field (a foot, the net's floor)
// and on the post are skipped; 0 when fewer than 8 remain. Returns as soon as a line reaches
// `enough`.
double LineThroughBase(const FrameContext& ctx, const Eigen::Vector2d& base_m, const Eigen::Vector2d& base_px, double width_px,
                       const GoalPostOptions& o, double enough);

// Is a crossbar endpoint near where the top of a post standing at base3 would be?
bool CrossbarNear(const std::vector<Eigen::Vector2d>& crossbar_ends_px, const Projection& proj, const Eigen::Vector3d& base3,
                  const Eigen::Vector2d& base_px, const GoalPostOptions& o);

// The white run across row p.y that holds p, or starts within `reach` px of it: [first, last]
// columns; nullopt when there is no white there.
std::optional<std::pair<int, int>> WhiteRunAcross(const cv::Mat& white, const Eigen::Vector2d& p, int reach);

// The horizontal shift from a candidate onto the middle of its post: to the middle of the white
// run across the post a fifth of the way from base to top (at the bottom row the goal line's white
// joins the run), found within ceil(width_px) + 2 px; nullopt when there is no such run or it is
// wider than twice the post's width (+2 px).
std::optional<double> ShiftToPostMiddle(const cv::Mat& white, const Eigen::Vector2d& base_px, const Eigen::Vector2d& top_px,
                                        double width_px);

// A candidate often lies on one edge of its post: move a check point `shift` px into the post,
// towards the side with more white (within r px), so the hue check looks at the post and not at
// what is behind it.
cv::Point IntoThePost(const cv::Mat& white, cv::Point p, int shift, int r);
}  // namespace sv::vision::goal_posts
