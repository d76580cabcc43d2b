#include "vision/detectors/goal_posts/post_measures.h"

#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>

namespace sv::vision {
namespace goal_posts {

double PostWidthPx(const Projection& proj, const Eigen::Vector2d& base_m, double diameter_m) {
  const double distance = base_m.norm();
  double width_px = proj.camera().model().fx() * diameter_m / std::max(0.3, distance);
  if (distance > 1e-6) {
    const Eigen::Vector3d base3(base_m.x(), base_m.y(), 0.0);
    const Eigen::Vector3d side = Eigen::Vector3d(-base_m.y(), base_m.x(), 0.0) / distance * (0.5 * diameter_m);
    const auto l = proj.EgoToPixel(base3 - side), r = proj.EgoToPixel(base3 + side);
    if (l && r) width_px = std::max(1.0, (*l - *r).norm());
  }
  return width_px;
}


double BarFraction(const cv::Mat& value, const Camera& cam, const Eigen::Vector2d& base_px, const Eigen::Vector2d& top_px,
                   double width_px, int contrast) {
  const Eigen::Vector2d along = top_px - base_px;
  if (along.norm() < 1e-9) return 0.0;
  const Eigen::Vector2d across = Eigen::Vector2d(-along.y(), along.x()).normalized();
  auto v_at = [&](const Eigen::Vector2d& q) -> int {
    const int u = cvRound(q.x()), v = cvRound(q.y());
    return u < 0 || v < 0 || u >= value.cols || v >= value.rows ? -1 : value.at<uint8_t>(v, u);
  };
  const double inner = std::max(0.0, 0.5 * width_px - 1.0), outer = 0.5 * width_px + 2.0;
  const Tally bars = TallyAlong(base_px, top_px, [&](const Eigen::Vector2d& q) -> std::optional<bool> {
    if (!cam.model().InImage(q)) return std::nullopt;
    for (double c = -width_px; c <= width_px; c += 1.0) {
      const Eigen::Vector2d m = q + c * across;
      const int in_l = v_at(m - inner * across), in_r = v_at(m + inner * across), mid = v_at(m);
      const int out_l = v_at(m - outer * across), out_r = v_at(m + outer * across);
      if (in_l < 0 || in_r < 0 || out_l < 0 || out_r < 0) continue;
      if (std::min({in_l, in_r, mid}) - std::max(out_l, out_r) >= contrast) return true;
    }
    return false;
  });
  return bars.seen > 0 ? static_cast<double>(bars.held) / bars.seen : 0.0;
}


const cv::Mat& BaseLineChannel(const FrameContext& ctx, const GoalPostOptions& o) {
  return o.posed_rules.base_line_on_line_channel && !ctx.line_channel.empty() ? ctx.line_channel : ctx.planes[2];
}

int LineAtBase(const FrameContext& ctx, const Eigen::Vector2d& base_m, const Eigen::Vector2d& base_px,
                const Eigen::Vector2d& top_px, double width_px, const GoalPostOptions& o) {
  const Segment2 axis{base_px, top_px};
  const cv::Mat& brightness = BaseLineChannel(ctx, o);
  // Far away the ring shrinks to a few pixels: keep it at least 6 px across the ground's image.
  const double m_per_px = o.post_diameter_m / std::max(width_px, 1e-6);
  const double radius = std::max(o.posed_rules.base_line_radius_m, 6.0 * m_per_px);
  std::vector<int> values;
  for (int k = 0; k < 32; ++k) {
    const double a = 2 * M_PI * k / 32;
    const auto px = ctx.projection.EgoToPixel({base_m.x() + radius * std::cos(a), base_m.y() + radius * std::sin(a), 0.0});
    if (!px || !ctx.projection.camera().model().InImage(*px)) continue;
    if (DistanceToSegment(*px, axis) < width_px) continue;  // the post (or a leg) itself
    const cv::Point p(cvRound(px->x()), cvRound(px->y()));
    if (ctx.green_mask.at<uint8_t>(p) == 0 && ctx.white_mask.at<uint8_t>(p) == 0) continue;  // not field (a foot, a shadow)
    if (!ctx.field_mask.empty() && ctx.field_mask.at<uint8_t>(p) == 0) continue;  // beyond the field's boundary (the hall's floor)
    values.push_back(brightness.at<uint8_t>(p));
  }
  if (values.size() < 8) return -1;
  std::vector<int> sorted = values;
  std::nth_element(sorted.begin(), sorted.begin() + static_cast<long>(sorted.size() / 2), sorted.end());
  const int median = sorted[sorted.size() / 2];
  std::nth_element(sorted.begin(), sorted.end() - 2, sorted.end());
  return sorted[sorted.size() - 2] - median;
}

double LineThroughBase(const FrameContext& ctx, const Eigen::Vector2d& base_m, const Eigen::Vector2d& base_px, double width_px,
                       const GoalPostOptions& o, double enough) {
  const Projection& proj = ctx.projection;
  const auto& model = proj.camera().model();
  const cv::Mat& value = BaseLineChannel(ctx, o);
  // The ground's local image Jacobian at the base gives each direction's image direction and scale.
  constexpr double kStep = 0.05;
  const auto p0 = proj.EgoToPixel({base_m.x(), base_m.y(), 0.0});
  const auto px = proj.EgoToPixel({base_m.x() + kStep, base_m.y(), 0.0});
  const auto py = proj.EgoToPixel({base_m.x(), base_m.y() + kStep, 0.0});
  if (!p0 || !px || !py || base_m.norm() < 1e-6) return 0.0;
  Eigen::Matrix2d jacobian;
  jacobian << (*px - *p0) / kStep, (*py - *p0) / kStep;
  const Eigen::Vector2d sight = base_m.normalized();
  const double max_cos = std::cos(o.posed_rules.line_through_min_angle_deg * M_PI / 180.0);
  const auto field = [&](int u, int v) { return ctx.green_mask.at<uint8_t>(v, u) != 0 || ctx.white_mask.at<uint8_t>(v, u) != 0; };
  double best = 0.0;
  for (int k = 0; k < 36; ++k) {
    const double angle = M_PI * k / 36;
    const Eigen::Vector2d dir(std::cos(angle), std::sin(angle)), normal(-dir.y(), dir.x());
    if (std::abs(dir.dot(sight)) > max_cos) continue;
    Eigen::Vector2d dir_px = jacobian * dir;
    const double length_px = dir_px.norm() * o.posed_rules.line_through_length_m;
    if (length_px < 4.0) continue;
    dir_px.normalize();
    const Eigen::Vector2d normal_px(-dir_px.y(), dir_px.x());
    const double across_px_per_m = std::abs((jacobian * normal).dot(normal_px));
    const double side_px = std::max(2.5, 0.12 * across_px_per_m), shift_px = std::max(1.5, 0.05 * across_px_per_m);
    const int steps = std::clamp(static_cast<int>(length_px), 8, 32);
    // Offsets half a pixel apart at least (finer ones round to the same pixels), at most 9.
    const int shifts = std::clamp(static_cast<int>(shift_px / 0.5), 1, 4);
    for (int s = -shifts; s <= shifts; ++s) {
      const Eigen::Vector2d start = base_px + normal_px * (shift_px * s / shifts);
      double sum = 0.0, sum_sq = 0.0;
      int n = 0;
      for (int i = -steps; i <= steps; ++i) {
        const double t = length_px * i / steps;
        if (std::abs(t) < std::max(width_px, 2.0)) continue;
        const Eigen::Vector2d on = start + t * dir_px, side_a = on + side_px * normal_px, side_b = on - side_px * normal_px;
        if (!model.InImage(on, 1.0) || !model.InImage(side_a, 1.0) || !model.InImage(side_b, 1.0)) continue;
        const int u0 = cvRound(on.x()), v0 = cvRound(on.y()), ua = cvRound(side_a.x()), va = cvRound(side_a.y()),
                  ub = cvRound(side_b.x()), vb = cvRound(side_b.y());
        if (!field(u0, v0) || !field(ua, va) || !field(ub, vb)) continue;
        const int v_on = value.at<uint8_t>(v0, u0);
        const double d = std::min(v_on - value.at<uint8_t>(va, ua), v_on - value.at<uint8_t>(vb, ub));
        sum += d;
        sum_sq += d * d;
        ++n;
      }
      if (n < 8) continue;
      const double mean = sum / n, sd = std::sqrt(std::max(1.0, sum_sq / n - mean * mean));
      best = std::max(best, mean / sd * std::sqrt(static_cast<double>(n)));
      if (best >= enough) return best;
    }
  }
  return best;
}


bool CrossbarNear(const std::vector<Eigen::Vector2d>& crossbar_ends_px, const Projection& proj, const Eigen::Vector3d& base3,
                  const Eigen::Vector2d& base_px, const GoalPostOptions& o) {
  const auto top_px = proj.EgoToPixel(base3 + Eigen::Vector3d(0, 0, o.goal_height_m));
  if (!top_px) return false;
  const double radius = o.appearance.crossbar_search_ratio * (*top_px - base_px).norm();
  return std::any_of(crossbar_ends_px.begin(), crossbar_ends_px.end(),
                     [&](const Eigen::Vector2d& e) { return (e - *top_px).norm() < radius; });
}

std::optional<std::pair<int, int>> WhiteRunAcross(const cv::Mat& white, const Eigen::Vector2d& p, int reach) {
  const int v = cvRound(p.y()), u = cvRound(p.x());
  if (v < 0 || v >= white.rows || u < 0 || u >= white.cols) return std::nullopt;
  const uint8_t* row = white.ptr<uint8_t>(v);
  int start = -1;
  for (int d = 0; d <= reach && start < 0; ++d) {
    if (u - d >= 0 && row[u - d]) start = u - d;
    else if (u + d < white.cols && row[u + d]) start = u + d;
  }
  if (start < 0) return std::nullopt;
  int first = start, last = start;
  while (first > 0 && row[first - 1]) --first;
  while (last + 1 < white.cols && row[last + 1]) ++last;
  return std::make_pair(first, last);
}

std::optional<double> ShiftToPostMiddle(const cv::Mat& white, const Eigen::Vector2d& base_px, const Eigen::Vector2d& top_px,
                                        double width_px) {
  const Eigen::Vector2d probe = base_px + 0.2 * (top_px - base_px);
  const auto run = WhiteRunAcross(white, probe, static_cast<int>(std::ceil(width_px)) + 2);
  if (!run || run->second - run->first + 1 > 2.0 * width_px + 2) return std::nullopt;
  return run->first + 0.5 * (run->second - run->first) - probe.x();
}

cv::Point IntoThePost(const cv::Mat& white, cv::Point p, int shift, int r) {
  if (p.y < 0 || p.y >= white.rows) return p;
  const uint8_t* row = white.ptr<uint8_t>(p.y);
  int left = 0, right = 0;
  for (int d = 1; d <= 2 * r; ++d) {
    if (p.x - d >= 0) left += row[p.x - d] != 0;
    if (p.x + d < white.cols) right += row[p.x + d] != 0;
  }
  if (left == right) return p;
  return {p.x + (right > left ? shift : -shift), p.y};
}

}  // namespace goal_posts

bool WindowShowsColour(const cv::Mat& bgr_image, const std::array<cv::Mat, 3>& hsv_planes, const cv::Point& p, int r,
                       const GoalPostOptions& o) {
  const cv::Mat& sat = hsv_planes[1];
  int coloured = 0, total = 0, lit = 0;
  double b_sum = 0, g_sum = 0, r_sum = 0;
  int h_min = 255, h_max = -1;
  for (int dv = -r; dv <= r; ++dv)
    for (int du = -r; du <= r; ++du) {
      const int u = p.x + du, v = p.y + dv;
      if (u < 0 || v < 0 || u >= sat.cols || v >= sat.rows) continue;
      ++total;
      // Colour needs light: in dark pixels S and H are noise.
      if (hsv_planes[2].at<uint8_t>(v, u) < o.appearance.hue_value_min) continue;
      ++lit;
      const cv::Vec3b& bgr = bgr_image.at<cv::Vec3b>(v, u);
      b_sum += bgr[0];
      g_sum += bgr[1];
      r_sum += bgr[2];
      const int s_uv = sat.at<uint8_t>(v, u);
      // Sensor noise saturates single pixels of a grey post in dim light: a hue counts only on
      // clearly coloured pixels, and the window's mean colour decides the rest.
      if (s_uv < 2 * o.appearance.hue_saturation_min) continue;
      ++coloured;
      const int h = hsv_planes[0].at<uint8_t>(v, u);
      h_min = std::min(h_min, h);
      h_max = std::max(h_max, h);
    }
  if (total == 0 || lit == 0) return false;
  // A white post is unsaturated throughout; coloured parts (a robot's joints, markers, cables)
  // saturate the window's mean colour (noise averages out of it), or show strongly coloured
  // pixels of one hue or several.
  const double hi = std::max({b_sum, g_sum, r_sum}), lo = std::min({b_sum, g_sum, r_sum});
  const double mean_saturation = hi > 0 ? 255.0 * (hi - lo) / hi : 0.0;
  return mean_saturation >= o.appearance.hue_saturation_min || coloured > o.appearance.hue_coloured_fraction * total ||
         (coloured >= 2 && h_max - h_min > 20);
}

}  // namespace sv::vision
