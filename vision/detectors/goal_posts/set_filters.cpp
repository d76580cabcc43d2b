#include "vision/detectors/goal_posts/set_filters.h"

#include <algorithm>
#include <cmath>

#include "vision/detectors/goal_post_detector.h"
#include "vision/detectors/goal_posts/post_rules.h"
#include "vision/detectors/paper_probabilities.h"

namespace sv::vision {
namespace goal_posts {

std::vector<GoalPostDetection> DropDuplicates(std::vector<PostCandidate> posts, bool posed, const GoalPostOptions& o) {
  std::sort(posts.begin(), posts.end(), [](const PostCandidate& a, const PostCandidate& b) { return a.length_n > b.length_n; });
  std::vector<GoalPostDetection> kept;
  for (const PostCandidate& p : posts) {
    const bool duplicate = std::any_of(kept.begin(), kept.end(), [&](const GoalPostDetection& k) {
      return posed ? (k.base_m - p.base_m).norm() < o.set_filters.duplicate_distance_m
                   : (k.base_px - p.base_px).norm() < o.set_filters.duplicate_distance_px;
    });
    if (duplicate) continue;
    GoalPostDetection d;
    d.base_px = p.base_px;
    d.top_px = p.top_px;
    d.base_m = p.base_m;
    kept.push_back(d);
  }
  return kept;
}

std::vector<GoalPostDetection> DropBackFrames(const std::vector<GoalPostDetection>& posts, const GoalPostOptions& o) {
  std::vector<GoalPostDetection> front;
  for (const GoalPostDetection& p : posts) {
    const bool behind = std::any_of(posts.begin(), posts.end(), [&](const GoalPostDetection& q) {
      const double gap = (q.base_m - p.base_m).norm();
      return gap >= o.set_filters.back_frame_min_m && gap <= o.set_filters.back_frame_max_m && q.base_m.norm() < p.base_m.norm();
    });
    if (!behind) front.push_back(p);
  }
  return front;
}

std::vector<GoalPostDetection> DropInsideGoalMouths(const std::vector<GoalPostDetection>& posts, const GoalPostOptions& o,
                                                    std::vector<GoalPostResult::Rejection>& rejected) {
  if (!o.set_filters.goal_mouth_rule || posts.size() <= 2) return posts;
  std::vector<bool> inside(posts.size(), false);
  for (size_t i = 0; i < posts.size(); ++i)
    for (size_t j = i + 1; j < posts.size(); ++j) {
      const Eigen::Vector2d a = posts[i].base_m, ab = posts[j].base_m - a;
      if (std::abs(ab.norm() - o.goal_width_m) > 0.25 * o.goal_width_m) continue;
      for (size_t k = 0; k < posts.size(); ++k) {
        if (k == i || k == j) continue;
        const Eigen::Vector2d ak = posts[k].base_m - a;
        const double t = ak.dot(ab) / ab.squaredNorm();
        const double off = std::abs(ak.x() * ab.y() - ak.y() * ab.x()) / ab.norm();
        if (t > 0.1 && t < 0.9 && off < o.set_filters.back_frame_max_m + 0.5) inside[k] = true;
      }
    }
  std::vector<GoalPostDetection> kept;
  for (size_t k = 0; k < posts.size(); ++k) {
    if (inside[k]) rejected.push_back({posts[k].base_px, posts[k].top_px, "inside a goal's mouth (net or back frame)"});
    else kept.push_back(posts[k]);
  }
  return kept;
}

std::vector<GoalPostDetection> DropInsideImageGoalMouths(const std::vector<GoalPostDetection>& posts, const GoalPostOptions& o,
                                                         std::vector<GoalPostResult::Rejection>& rejected) {
  if (!o.image_rules.no_pose_goal_mouth_rule || posts.size() <= 2) return posts;
  auto candidate = [](const GoalPostDetection& d) {
    PostCandidate c;
    c.base_px = d.base_px;
    c.top_px = d.top_px;
    return c;
  };
  auto length = [](const GoalPostDetection& d) { return (d.top_px - d.base_px).norm(); };
  std::vector<bool> inside(posts.size(), false);
  for (size_t i = 0; i < posts.size(); ++i)
    for (size_t j = i + 1; j < posts.size(); ++j) {
      if (!GoalPartners(candidate(posts[i]), candidate(posts[j]), o)) continue;
      const double du = posts[j].base_px.x() - posts[i].base_px.x();
      for (size_t k = 0; k < posts.size(); ++k) {
        if (k == i || k == j) continue;
        const double t = (posts[k].base_px.x() - posts[i].base_px.x()) / du;
        if (t > 0.1 && t < 0.9 && length(posts[k]) < 0.9 * ((1 - t) * length(posts[i]) + t * length(posts[j]))) inside[k] = true;
      }
    }
  std::vector<GoalPostDetection> kept;
  for (size_t k = 0; k < posts.size(); ++k) {
    if (inside[k]) rejected.push_back({posts[k].base_px, posts[k].top_px, "inside a goal's mouth (net, back frame or beyond)"});
    else kept.push_back(posts[k]);
  }
  return kept;
}

std::vector<GoalPostDetection> DropFences(const std::vector<GoalPostDetection>& posts, const GoalPostOptions& o,
                                          std::vector<GoalPostResult::Rejection>& rejected) {
  if (!o.image_rules.no_pose_fence_rule || posts.size() < 3) return posts;
  std::vector<size_t> order(posts.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](size_t a, size_t b) { return posts[a].base_px.x() < posts[b].base_px.x(); });
  auto length = [&](size_t k) { return (posts[k].top_px - posts[k].base_px).norm(); };
  // Whether two posts are alike: about one length, their bases on about one row.
  auto alike = [&](size_t a, size_t b) {
    const double la = length(a), lb = length(b);
    return std::max(la, lb) <= 1.25 * std::min(la, lb) &&
           std::abs(posts[a].base_px.y() - posts[b].base_px.y()) <= 0.25 * std::max(la, lb);
  };
  auto gap = [&](size_t a, size_t b) { return posts[b].base_px.x() - posts[a].base_px.x(); };
  std::vector<bool> fence(posts.size(), false);
  size_t start = 0;  // the run order[start..i] holds alike, evenly spaced posts
  for (size_t i = 1; i <= order.size(); ++i) {
    bool continues = i < order.size() && alike(order[i - 1], order[i]) && gap(order[i - 1], order[i]) > 0;
    if (continues && i - start >= 2) {
      const double g0 = gap(order[i - 2], order[i - 1]), g1 = gap(order[i - 1], order[i]);
      continues = g1 >= 0.75 * g0 && g1 <= g0 / 0.75;
    }
    if (continues) continue;
    if (i - start >= 3)
      for (size_t k = start; k < i; ++k) fence[order[k]] = true;
    start = i < order.size() && alike(order[i - 1], order[i]) ? i - 1 : i;
  }
  std::vector<GoalPostDetection> kept;
  for (size_t k = 0; k < posts.size(); ++k) {
    if (fence[k]) rejected.push_back({posts[k].base_px, posts[k].top_px, "a fence's upright (three or more alike, evenly spaced)"});
    else kept.push_back(posts[k]);
  }
  return kept;
}

void SetGoalProbability(std::vector<GoalPostDetection>& posts, bool posed, const GoalPostOptions& o) {
  std::vector<Eigen::Vector2d> bases_m;
  for (const GoalPostDetection& p : posts) bases_m.push_back(p.base_m);
  // Eq. (3) needs the posts' ground distance for n = 2; without a pose that case takes n = 1's 3/4.
  const double probability = posed || bases_m.size() != 2 ? GoalPostProbability(bases_m, o.goal_width_m) : 0.75;
  for (GoalPostDetection& p : posts) p.probability = probability;
}

}  // namespace goal_posts

int DropPostsOnRobots(std::vector<GoalPostDetection>& posts, const std::vector<ObstacleDetection>& robots,
                      const Projection& proj, const GoalPostOptions& o) {
  if (o.set_filters.on_robot_margin_px < 0) return 0;
  // Each robot's body in the image: from its feet straight up to robot_height_m (through the
  // lens, so it leans as the robot does at the image's sides), as wide as its feet or its arms.
  struct Body {
    Segment2 axis;
    double half_width, distance;
    Eigen::Vector4d box;
  };
  std::vector<Body> bodies;
  for (const ObstacleDetection& r : robots) {
    const auto top = proj.EgoToPixel({r.ego_m.x(), r.ego_m.y(), o.set_filters.robot_height_m});
    const Eigen::Vector2d foot(r.box_px[0] + 0.5 * r.box_px[2], r.box_px[1] + r.box_px[3]);
    // As wide as its feet plus the margin, or as its shoulders and arms (robot_half_width_m each
    // side, at half its height), whichever is wider.
    double half_width = 0.5 * r.box_px[2] + o.set_filters.on_robot_margin_px;
    const double d = std::max(0.3, r.ego_m.norm());
    const Eigen::Vector2d side = Eigen::Vector2d(-r.ego_m.y(), r.ego_m.x()) / d * o.set_filters.robot_half_width_m;
    const auto a = proj.EgoToPixel({r.ego_m.x() + side.x(), r.ego_m.y() + side.y(), 0.5 * o.set_filters.robot_height_m});
    const auto b = proj.EgoToPixel({r.ego_m.x() - side.x(), r.ego_m.y() - side.y(), 0.5 * o.set_filters.robot_height_m});
    if (a && b) half_width = std::max(half_width, 0.5 * (*a - *b).norm());
    bodies.push_back({{foot, top.value_or(Eigen::Vector2d(foot.x(), -1e6))}, half_width, r.ego_m.norm(), r.box_px});
  }
  auto on_a_robot = [&](const GoalPostDetection& p) {
    return std::any_of(bodies.begin(), bodies.end(), [&](const Body& b) {
      const double m = o.set_filters.on_robot_margin_px;
      const bool in_feet_columns = p.base_px.x() >= b.box[0] - m && p.base_px.x() <= b.box[0] + b.box[2] + m;
      // A base in the robot's own box (its feet), whatever the distances, is the end of its leg.
      if (in_feet_columns && p.base_px.y() >= b.box[1] - m && p.base_px.y() <= b.box[1] + b.box[3] + m) return true;
      if (b.distance >= p.base_m.norm() || p.base_px.y() >= b.axis.a.y()) return false;
      return in_feet_columns || DistanceToSegment(p.base_px, b.axis) <= b.half_width;
    });
  };
  const size_t before = posts.size();
  posts.erase(std::remove_if(posts.begin(), posts.end(), on_a_robot), posts.end());
  if (posts.size() != before) {
    std::vector<Eigen::Vector2d> bases_m;
    for (const GoalPostDetection& p : posts) bases_m.push_back(p.base_m);
    const double probability = GoalPostProbability(bases_m, o.goal_width_m);
    for (GoalPostDetection& p : posts) p.probability = probability;
  }
  return static_cast<int>(before - posts.size());
}

}  // namespace sv::vision
