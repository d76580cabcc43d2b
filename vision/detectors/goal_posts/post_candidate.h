#pragma once
// One vertical candidate on its way through the goal-post detector (goal_post_detector.h): the
// base stage makes it from a merged segment, the rule chains (post_rules.h) judge it and may refine
// it (a walk up the post, a cut at the expected top), and what passes becomes a GoalPostDetection.
#include <Eigen/Core>

namespace sv::vision::goal_posts {

struct PostCandidate {
  Eigen::Vector2d bottom_n{0, 0}, top_n{0, 0};    // its ends in the normalized plane (bottom: the base)
  Eigen::Vector2d base_px{0, 0}, top_px{0, 0};    // the same in pixels
  // The merged segment's length in the normalized plane (after the posed walk up: base to top);
  // of two duplicates the longer is kept.
  double length_n = 0.0;
  // Set by the posed rules: the base on the ground (ego, m; 0 without a pose), where a post standing
  // there would have its top (normalized plane), its full and its in-image length (normalized), its
  // width in the image at the base (px; without a pose, from its length when the bar test is on),
  // the post's middle at the base (px and m), and whether a painted line crosses the ring there.
  Eigen::Vector2d base_m{0, 0};
  Eigen::Vector2d top_expected_n{0, 0};
  double full_n = 0.0, visible_n = 0.0;
  double width_px = 0.0;
  Eigen::Vector2d centre_px{0, 0}, centre_m{0, 0};
  bool line_at_base = false;
};

}  // namespace sv::vision::goal_posts
