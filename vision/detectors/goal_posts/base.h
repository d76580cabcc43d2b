#pragma once
// Stage 2 of the goal-post detector (goal_post_detector.h): a vertical candidate's base. Hough
// often finds only the upper part of a post, and the base is what the rules and the ego position
// need: the candidate is walked on down its post (WalkToPostBase, declared with the detector) and
// cut back where its axis meets grass (EndAtGrass). Whether the base is on the field is the
// first rule of both chains (post_rules.h).
#include <optional>

#include <opencv2/core/mat.hpp>

#include "vision/detectors/goal_post_options.h"
#include "vision/detectors/goal_posts/post_candidate.h"
#include "vision/percepts/frame_context.h"

namespace sv::vision::goal_posts {

// Walks from a candidate's lower end further down its line while the post continues: white in the
// mask, or unsaturated and at least as bright as 70 % of the candidate itself (a post's foot in
// shadow drops out of the white range first; grass is saturated), across gaps up to max_gap px, +-1 px sideways, at most max_steps px.
// Hough often finds only the upper part of a post, and the base is what the rejections and the ego
// position need. With the ends swapped it walks up from the top instead.
Eigen::Vector2d ExtendDown(const cv::Mat& white, const cv::Mat& value, const cv::Mat& saturation, const Eigen::Vector2d& bottom,
                           const Eigen::Vector2d& top, int max_gap, int max_saturation, int max_steps = 400);
// The candidate of merged segment `s` (normalized plane): its lower end (the one whose ray points
// lower; without a pose, lower in the image) walked down to the base (with base_search_gap_px;
// with a pose and recentre_base also down the post's middle) and cut at grass (grass_on_axis_px).
// nullopt when an end does not map to a pixel. `white_mask` as for FindPostCandidates.
std::optional<PostCandidate> StartCandidate(const FrameContext& ctx, const cv::Mat& white_mask, const Segment2& s,
                                            const GoalPostOptions& options);

}  // namespace sv::vision::goal_posts
