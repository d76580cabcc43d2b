#pragma once
// Stage 1 of the goal-post detector (goal_post_detector.h): the vertical candidates and the
// crossbar candidates. Hough segments of the white mask (and of V's edges next to it), searched
// per vertical strip over the field's columns at 1/scale resolution, and for crossbars only also
// of the locally bright mask above the horizon (GoalPostCandidateOptions); sorted by their angle
// to the world vertical (the image's without a pose) and merged by Algorithm 3, all in the
// normalized image plane, where world lines are straight.
#include <vector>

#include <opencv2/core/mat.hpp>

#include "vision/detectors/goal_post_options.h"
#include "vision/percepts/frame_context.h"

namespace sv::vision::goal_posts {

struct PostCandidates {
  std::vector<Segment2> vertical;    // merged, normalized plane
  std::vector<Segment2> horizontal;  // merged, normalized plane
  std::vector<Eigen::Vector2d> crossbar_ends_px;  // the horizontal candidates' endpoints, pixels
  std::vector<Segment2> crossbars_px;             // the horizontal candidates whose both ends map to pixels, pixels
};

// `white_mask`: the white mask the posts are judged by (ctx.white_relative_mask, or ctx.white_mask).
// Reads ctx.planes, ctx.field_polygon, ctx.field_mask, ctx.projection.
PostCandidates FindPostCandidates(const FrameContext& ctx, const cv::Mat& white_mask, const GoalPostOptions& options);

}  // namespace sv::vision::goal_posts
