#pragma once
// Stage 3 of the goal-post detector (goal_post_detector.h): the rule chains, as tables of named
// predicates. A candidate passes its chain when every rule passes, in order; the first that fails
// rejects it with that rule's reason (GoalPostResult::rejected). Some rules refine the candidate
// as they go (the walk up the post, the cut at the expected top) or measure what a later rule
// needs (the base on the ground, the post's width): the order is part of the chain. A rule with an
// empty rejection drops the candidate without a record (a projection that fails).
//
// With a pose (PosedPostRules): base on the field, on the ground, near enough; its length against a
// post standing there; top high enough and above the horizon; a painted line at its base (the
// cheap ring here); the field under the base; a crossbar near the expected top; the shared
// appearance rules (hue homogeneity, bright bar); then, where the ring found no line, a line
// through the base, last for it costs most (the rules before it change nothing it reads, so its
// place decides only the reason a candidate is rejected for, never whether it passes).
// Without one (ImagePostRules): base on the field, and not above the field's top edge; a minimum
// pixel length; top outside the field; mostly outside the field; a crossbar near the top, which is
// a bright bar as thick as the post; the shared appearance rules; then a partner post at the goal's
// width (GoalPostImageRuleOptions).
#include <string_view>
#include <vector>

#include <opencv2/core/mat.hpp>

#include "vision/detectors/goal_post_options.h"
#include "vision/detectors/goal_posts/post_candidate.h"
#include "vision/percepts/frame_context.h"

namespace sv::vision::goal_posts {

// What every rule may read besides the candidate.
struct PostRuleInputs {
  const FrameContext& ctx;
  const GoalPostOptions& options;
  const cv::Mat& white_mask;                            // as for FindPostCandidates
  const std::vector<Eigen::Vector2d>& crossbar_ends_px; // PostCandidates::crossbar_ends_px
  const std::vector<Segment2>& crossbars_px;            // PostCandidates::crossbars_px
  // The candidates that passed the chain's rules before the first that needs peers (has_partner);
  // nullptr before then.
  const std::vector<PostCandidate>* peers = nullptr;
};

struct PostRule {
  std::string_view name;       // the predicate's name (tests, docs/pipeline.md)
  std::string_view rejection;  // the reason recorded when it fails; empty: dropped without a record
  // Does the candidate pass? May refine it (see above).
  bool (*passes)(PostCandidate& candidate, const PostRuleInputs& in);
  // It judges a candidate against the others (PostRuleInputs::peers): the chain runs in two passes,
  // the rules before it over every candidate first.
  bool needs_peers = false;
};

const std::vector<PostRule>& PosedPostRules();
const std::vector<PostRule>& ImagePostRules();

// The chain for this frame (posed or not).
const std::vector<PostRule>& PostRulesFor(const FrameContext& ctx);

// The rule `name` of either chain; throws std::invalid_argument for an unknown name (tests).
const PostRule& PostRuleNamed(std::string_view name);

// Runs rules[begin, end) on `candidate` in order: nullptr when it passes them all, else the rule that failed.
const PostRule* FirstFailedRule(const std::vector<PostRule>& rules, size_t begin, size_t end, PostCandidate& candidate,
                                const PostRuleInputs& in);

// Are `a` and `b` (without a pose) the two posts of one goal as the image shows them? See
// GoalPostImageRuleOptions::no_pose_require_partner.
bool GoalPartners(const PostCandidate& a, const PostCandidate& b, const GoalPostOptions& options);

}  // namespace sv::vision::goal_posts
