#include "vision/detectors/goal_post_detector.h"

#include "vision/detectors/goal_posts/base.h"
#include "vision/detectors/goal_posts/candidates.h"
#include "vision/detectors/goal_posts/post_rules.h"
#include "vision/detectors/goal_posts/set_filters.h"

namespace sv::vision {

GoalPostResult DetectGoalPosts(const FrameContext& ctx, const GoalPostOptions& o) {
  using namespace goal_posts;
  GoalPostResult out;
  const cv::Mat& white_mask = ctx.white_relative_mask.empty() ? ctx.white_mask : ctx.white_relative_mask;
  const PostCandidates candidates = FindPostCandidates(ctx, white_mask, o);
  out.vertical_candidates = static_cast<int>(candidates.vertical.size());
  out.horizontal_candidates = static_cast<int>(candidates.horizontal.size());
  const PostRuleInputs in{ctx, o, white_mask, candidates.crossbar_ends_px};
  const std::vector<PostRule>& rules = PostRulesFor(ctx);
  std::vector<PostCandidate> passed;
  for (const Segment2& s : candidates.vertical) {
    std::optional<PostCandidate> c = StartCandidate(ctx, white_mask, s, o);
    if (!c) continue;
    if (const PostRule* failed = FirstFailedRule(rules, *c, in)) {
      if (!failed->rejection.empty()) out.rejected.push_back({c->base_px, c->top_px, std::string(failed->rejection)});
      continue;
    }
    passed.push_back(*c);
  }
  const bool posed = ctx.frame.has_pose;
  out.posts = DropDuplicates(std::move(passed), posed, o);
  if (posed) out.posts = DropInsideGoalMouths(DropBackFrames(out.posts, o), o, out.rejected);
  SetGoalProbability(out.posts, posed, o);
  return out;
}

}  // namespace sv::vision
