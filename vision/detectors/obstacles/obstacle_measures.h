#pragma once
// What the obstacle rules measure on a black component (obstacle_detector.h): its lit and solid
// part, its low width, whether a body stands on it or a ball caps it, whether it is a ball's patch,
// how unlit the frame is. Private to the detector and its tests.
#include <optional>

#include <opencv2/core/mat.hpp>

#include "vision/detectors/obstacle_options.h"
#include "vision/percepts/frame_context.h"

namespace sv::vision::obstacles {

// The pixels of component `label` at least `floor_v` bright in `value` (the component's frame);
// when `solid`, less those within 2 px of the component's pixels below half of floor_v (a
// shadow's rim) and opened with a 3x3 square: their box, their count, and the lowest row with two or
// more of them (its column sum and count). Box and row are in the frame of `labels`.
struct LitPixels {
  cv::Rect box;
  int pixels = 0;
  int bottom_row = -1;
  double bottom_sum = 0;
  int bottom_count = 0;
};
std::optional<LitPixels> LitPart(const cv::Mat& labels, int label, const cv::Rect& local, const cv::Mat& value, double floor_v,
                                 bool solid);

// The widest span (first to last pixel) of component `label` in the lowest `rows` rows of `box`
// (image pixels; `labels` covers the image from `origin`).
int WidestLowSpan(const cv::Mat& labels, int label, const cv::Point& origin, const cv::Rect& box, int rows);

// Five points standing_low_m..standing_high_m above `ground`, projected into the image: does at
// least min_standing_fraction of those in view show a body? Each looks at a row span of
// +-half_px (between two legs the grass shows through) and needs 30 % body pixels: neither grass
// nor black (black counts inside the field: a dark leg, not the unlit floor beyond it).
bool SomethingStandsOn(const FrameContext& ctx, const Eigen::Vector2d& ground, int half_px, const ObstacleGroundRuleOptions& o);

// A ball on it: white at half the ball's height above `ground` and no longer white at one and a
// half times it (a white leg goes on up; a ball's shadow or patch is capped by the ball).
bool BallOn(const FrameContext& ctx, const cv::Mat& white_mask, const Eigen::Vector2d& ground, int half_px, double diameter_m);

// A ball's dark patch (on its rim, or with another patch above it, where BallOn sees no white):
// the component is at most half a ball across, and the white within 2 px of it, with it, fills a
// box about as tall as the silhouette of a ball standing at the component's lowest row ([0.6, 1.5]
// of it) and about as wide ([0.6, 1.6]), reaching past the component by 0.4 of a ball across and
// up and down. The white is taken as it is and, when that reaches too
// far, opened 3x3 (a net's thin mesh behind the ball joins it to the rest of the image; in dim
// light the ball's own white is too speckled to survive the opening). A foot's white is the
// robot's leg and body, which reaches far higher, or there is none (dark legs). When neither
// white has a ball's shape, the white with the ball's grey shade (below) is judged the same way.
bool PatchOfABall(const FrameContext& ctx, const cv::Mat& white_mask, const cv::Rect& box, double diameter_m);

// The share of the pixels that are not grass (every 4th row and column) darker than V dark_v.
double UnlitShare(const FrameContext& ctx, int dark_v);

// Two boxes closer than gap_px in the image, sideways and up or down.
bool Touching(const cv::Rect& a, const cv::Rect& b, int gap_px);

}  // namespace sv::vision::obstacles
