#include "vision/detectors/goal_posts/base.h"

#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>

#include "vision/detectors/goal_post_detector.h"
#include "vision/detectors/goal_posts/post_measures.h"

namespace sv::vision {
namespace goal_posts {

Eigen::Vector2d ExtendDown(const cv::Mat& white, const cv::Mat& value, const cv::Mat& saturation, const Eigen::Vector2d& bottom,
                           const Eigen::Vector2d& top, int max_gap, int max_saturation, int max_steps) {
  const Eigen::Vector2d d = bottom - top;
  const double n = d.norm();
  if (n < 1e-9) return bottom;
  const Eigen::Vector2d step = d / n;
  // Whether q's pixel and its left and right neighbours are in the image (q rounded, as it is read).
  auto inside = [&](const Eigen::Vector2d& q) {
    const int u = cvRound(q.x()), v = cvRound(q.y());
    return u >= 1 && v >= 0 && u < white.cols - 1 && v < white.rows;
  };
  std::vector<int> along;
  for (double t = 0; t <= n; t += 2.0) {
    const Eigen::Vector2d q = top + t * step;
    if (inside(q)) along.push_back(value.at<uint8_t>(cvRound(q.y()), cvRound(q.x())));
  }
  if (along.empty()) return bottom;
  std::nth_element(along.begin(), along.begin() + static_cast<long>(along.size() / 2), along.end());
  const int bright = static_cast<int>(0.7 * along[along.size() / 2]);
  Eigen::Vector2d last = bottom;
  int gap = 0;
  for (int k = 1; k < max_steps && gap <= max_gap; ++k) {
    const Eigen::Vector2d q = bottom + k * step;
    if (!inside(q)) break;
    const int u = cvRound(q.x()), v = cvRound(q.y());
    const uint8_t* w = white.ptr<uint8_t>(v);
    const uint8_t* val = value.ptr<uint8_t>(v);
    const uint8_t* sat = saturation.ptr<uint8_t>(v);
    bool post = w[u - 1] | w[u] | w[u + 1];
    for (int du = -1; du <= 1 && !post; ++du) post = val[u + du] >= bright && sat[u + du] <= max_saturation;
    if (post) {
      last = q;
      gap = 0;
    } else {
      ++gap;
    }
  }
  return last;
}

}  // namespace goal_posts

using goal_posts::ExtendDown;
using goal_posts::ShiftToPostMiddle;

Eigen::Vector2d WalkToPostBase(const cv::Mat& white, const cv::Mat& value, const cv::Mat& saturation, const Eigen::Vector2d& bottom_px,
                               const Eigen::Vector2d& top_px, const std::function<std::optional<double>(const Eigen::Vector2d&)>& width_px_at,
                               const GoalPostOptions& o) {
  const Eigen::Vector2d base = ExtendDown(white, value, saturation, bottom_px, top_px, o.base.base_search_gap_px, o.base.extend_max_saturation);
  if (!o.base.recentre_base || !width_px_at) return base;
  const auto w = width_px_at(base);
  if (!w) return base;
  const auto to_middle = ShiftToPostMiddle(white, base, top_px, *w);
  if (!to_middle) return base;
  const double shift = std::clamp(*to_middle, -*w, *w);
  if (std::abs(shift) < 1.0) return base;
  const Eigen::Vector2d offset(shift, 0.0);
  const Eigen::Vector2d lower =
      ExtendDown(white, value, saturation, base + offset, top_px + offset, o.base.base_search_gap_px, o.base.extend_max_saturation);
  // Kept only when it is lower, by more than two pixels along the post.
  const Eigen::Vector2d down = base - top_px;
  return (lower - base).dot(down) > down.norm() * 2.0 ? lower : base;
}

std::optional<Eigen::Vector2d> EndAtGrass(const cv::Mat& green, const Eigen::Vector2d& top, const Eigen::Vector2d& base, int run,
                                          int half_width) {
  const Eigen::Vector2d d = base - top;
  const double length = d.norm();
  if (length <= 1.0) return std::nullopt;
  const Eigen::Vector2d step = d / length;
  int grass = 0;
  for (int t = 0; t <= static_cast<int>(length); ++t) {
    const Eigen::Vector2d q = top + t * step;
    const int u = cvRound(q.x()), v = cvRound(q.y());
    bool all_grass = u >= half_width && v >= 0 && u < green.cols - half_width && v < green.rows;
    if (all_grass) {
      const uint8_t* g = green.ptr<uint8_t>(v);
      for (int du = -half_width; du <= half_width && all_grass; ++du) all_grass = g[u + du] != 0;
    }
    grass = all_grass ? grass + 1 : 0;
    if (grass >= run) {
      const Eigen::Vector2d end = top + (t - run) * step;
      return (end - top).norm() > 4.0 ? std::optional<Eigen::Vector2d>(end) : std::nullopt;
    }
  }
  return std::nullopt;
}

namespace goal_posts {

std::optional<PostCandidate> StartCandidate(const FrameContext& ctx, const cv::Mat& white_mask, const Segment2& s,
                                            const GoalPostOptions& o) {
  const Projection& proj = ctx.projection;
  const Camera& cam = proj.camera();
  const bool posed = ctx.frame.has_pose;
  // The bottom is the end whose ray points lower (without a pose: lower in the image).
  const bool a_lower = posed ? proj.NormalizedToRay(s.a)->z() < proj.NormalizedToRay(s.b)->z() : s.a.y() > s.b.y();
  PostCandidate c;
  c.bottom_n = a_lower ? s.a : s.b;
  c.top_n = a_lower ? s.b : s.a;
  c.length_n = s.Length();
  const auto base_px = cam.NormalizedToPixel(c.bottom_n);
  const auto top_px = cam.NormalizedToPixel(c.top_n);
  if (!base_px || !top_px) return std::nullopt;
  c.base_px = *base_px;
  c.top_px = *top_px;
  if (o.base.base_search_gap_px > 0) {
    // The post's width at the first base, for the walk down its middle (needs the ground).
    auto width_at = [&](const Eigen::Vector2d& base) -> std::optional<double> {
      if (!posed) return std::nullopt;
      const auto g = proj.PixelToGround(base, o.max_distance_m + 1.0);
      if (!g) return std::nullopt;
      return PostWidthPx(proj, *g, o.post_diameter_m);
    };
    c.base_px = WalkToPostBase(white_mask, ctx.planes[2], ctx.planes[1], c.base_px, c.top_px, width_at, o);
    if (const auto n = cam.PixelToNormalized(c.base_px)) c.bottom_n = *n;
  }
  if (o.base.grass_on_axis_px > 0) {
    if (const auto cut = EndAtGrass(ctx.green_mask, c.top_px, c.base_px, o.base.grass_on_axis_px, o.base.grass_half_width_px)) {
      c.base_px = *cut;
      if (const auto n = cam.PixelToNormalized(c.base_px)) c.bottom_n = *n;
    }
  }
  return c;
}

}  // namespace goal_posts

}  // namespace sv::vision
