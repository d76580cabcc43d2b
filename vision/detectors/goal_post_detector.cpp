#include "vision/detectors/goal_post_detector.h"

#include <algorithm>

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
  PostRuleInputs in{ctx, o, white_mask, candidates.crossbar_ends_px, candidates.crossbars_px};
  const std::vector<PostRule>& rules = PostRulesFor(ctx);
  // Pass 1: the rules before the first that judges a candidate against the others; pass 2 the rest.
  const size_t split = static_cast<size_t>(std::find_if(rules.begin(), rules.end(), [](const PostRule& r) { return r.needs_peers; }) - rules.begin());
  auto reject = [&](const PostCandidate& c, const PostRule& failed) {
    if (!failed.rejection.empty()) out.rejected.push_back({c.base_px, c.top_px, std::string(failed.rejection)});
  };
  std::vector<PostCandidate> peers;
  for (const Segment2& s : candidates.vertical) {
    std::optional<PostCandidate> c = StartCandidate(ctx, white_mask, s, o);
    if (!c) continue;
    if (const PostRule* failed = FirstFailedRule(rules, 0, split, *c, in)) reject(*c, *failed);
    else peers.push_back(*c);
  }
  in.peers = &peers;
  std::vector<PostCandidate> passed;
  for (PostCandidate c : peers) {
    if (const PostRule* failed = FirstFailedRule(rules, split, rules.size(), c, in)) reject(c, *failed);
    else passed.push_back(c);
  }
  const bool posed = ctx.frame.has_pose;
  out.posts = DropDuplicates(std::move(passed), posed, o);
  if (posed) out.posts = DropInsideGoalMouths(DropBackFrames(out.posts, o), o, out.rejected);
  else out.posts = DropFences(DropInsideImageGoalMouths(out.posts, o, out.rejected), o, out.rejected);
  SetGoalProbability(out.posts, posed, o);
  return out;
}

}  // namespace sv::vision
