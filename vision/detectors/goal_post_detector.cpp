#include "vision/detectors/goal_post_detector.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <optional>

#include <opencv2/imgproc.hpp>

#include "vision/detectors/paper_probabilities.h"
#include "vision/detectors/probabilistic_hough.h"

namespace sv::vision {

bool GoalPostOptions::Check(std::string* why) const {
  auto fail = [&](const char* m) { if (why) *why = m; return false; };
  if (scale < 1 || scale > 4) return fail("scale: must be in [1, 4]");
  if (on_robot_margin_px < -1) return fail("on_robot_margin_px: must be >= -1");
  if (!(robot_height_m > 0)) return fail("robot_height_m: must be > 0");
  if (!(robot_half_width_m >= 0)) return fail("robot_half_width_m: must be >= 0");
  if (!(min_bar_fraction >= 0 && min_bar_fraction <= 1)) return fail("min_bar_fraction: must be in [0, 1]");
  if (bar_contrast < 0 || bar_contrast > 255) return fail("bar_contrast: must be in [0, 255]");
  if (strip_px < 16 || strip_px > 4096) return fail("strip_px: must be in [16, 4096]");
  if (!(value_canny_low > 0 && value_canny_low <= value_canny_high)) return fail("value_canny_low: must be in (0, value_canny_high]");
  if (!(base_line_radius_m > 0)) return fail("base_line_radius_m: must be > 0");
  if (!(min_field_under_base >= 0 && min_field_under_base <= 1)) return fail("min_field_under_base: must be in [0, 1]");
  if (!(post_diameter_m > 0)) return fail("post_diameter_m: must be > 0");
  if (!(back_frame_min_m >= 0 && back_frame_min_m <= back_frame_max_m)) return fail("back_frame_min_m: must be in [0, back_frame_max_m]");
  if (base_line_contrast < 0 || base_line_contrast > 255) return fail("base_line_contrast: must be in [0, 255]");
  if (!(base_on_found_line_m >= 0 && base_on_found_line_m <= 1)) return fail("base_on_found_line_m: must be in [0, 1]");
  if (found_line_contrast < 0 || found_line_contrast > 255) return fail("found_line_contrast: must be in [0, 255]");
  if (!(line_through_min_t >= 0)) return fail("line_through_min_t: must be >= 0");
  if (!(line_through_length_m > 0 && line_through_length_m <= 2)) return fail("line_through_length_m: must be in (0, 2]");
  if (!(line_through_min_angle_deg >= 0 && line_through_min_angle_deg < 90)) return fail("line_through_min_angle_deg: must be in [0, 90)");
  if (!(hough_threshold >= 1)) return fail("hough_threshold: must be >= 1");
  if (!(hough_min_length_px > 0)) return fail("hough_min_length_px: must be > 0");
  if (!(hough_max_gap_px >= 0)) return fail("hough_max_gap_px: must be >= 0");
  if (!(max_vertical_angle_deg > 0 && max_vertical_angle_deg <= 45)) return fail("max_vertical_angle_deg: must be in (0, 45]");
  if (!(min_horizontal_angle_deg >= 45 && min_horizontal_angle_deg <= 90)) return fail("min_horizontal_angle_deg: must be in [45, 90]");
  std::string w;
  if (!merge.Check(&w)) return fail("merge");
  if (!(min_length_ratio > 0 && min_length_ratio <= 1)) return fail("min_length_ratio: must be in (0, 1]");
  if (!(min_height_ratio >= 0 && min_height_ratio <= 1)) return fail("min_height_ratio: must be in [0, 1]");
  if (!(max_length_ratio >= 1)) return fail("max_length_ratio: must be >= 1");
  if (!(goal_height_m > 0)) return fail("goal_height_m: must be > 0");
  if (!(goal_width_m > 0)) return fail("goal_width_m: must be > 0");
  if (!(max_distance_m > 0)) return fail("max_distance_m: must be > 0");
  if (!(crossbar_distance_m >= 0)) return fail("crossbar_distance_m: must be >= 0");
  if (!(crossbar_search_ratio > 0)) return fail("crossbar_search_ratio: must be > 0");
  if (base_field_margin_px < 0 || base_field_margin_px > 50) return fail("base_field_margin_px: must be in [0, 50]");
  if (hue_points < 1 || hue_points > 50) return fail("hue_points: must be in [1, 50]");
  if (hue_window_px < 1 || hue_window_px > 10) return fail("hue_window_px: must be in [1, 10]");
  if (hue_saturation_min < 0 || hue_saturation_min > 255) return fail("hue_saturation_min: must be in [0, 255]");
  if (hue_value_min < 0 || hue_value_min > 255) return fail("hue_value_min: must be in [0, 255]");
  if (!(hue_coloured_fraction > 0 && hue_coloured_fraction <= 1)) return fail("hue_coloured_fraction: must be in (0, 1]");
  if (max_hue_changes < 0) return fail("max_hue_changes: must be >= 0");
  if (!(duplicate_distance_m >= 0)) return fail("duplicate_distance_m: must be >= 0");
  if (!(no_pose_min_length_px > 0)) return fail("no_pose_min_length_px: must be > 0");
  if (!(no_pose_min_above_field >= 0 && no_pose_min_above_field <= 1)) return fail("no_pose_min_above_field: must be in [0, 1]");
  if (!(duplicate_distance_px >= 0)) return fail("duplicate_distance_px: must be >= 0");
  if (base_search_gap_px < 0 || base_search_gap_px > 50) return fail("base_search_gap_px: must be in [0, 50]");
  if (extend_max_saturation < 0 || extend_max_saturation > 255) return fail("extend_max_saturation: must be in [0, 255]");
  if (crossbar_local_contrast < 0 || crossbar_local_contrast > 255) return fail("crossbar_local_contrast: must be in [0, 255]");
  if (grass_on_axis_px < 0 || grass_on_axis_px > 50) return fail("grass_on_axis_px: must be in [0, 50]");
  if (grass_half_width_px < 0 || grass_half_width_px > 20) return fail("grass_half_width_px: must be in [0, 20]");
  if (crossbar_local_window_px < 3 || crossbar_local_window_px > 1001) return fail("crossbar_local_window_px: must be in [3, 1001]");
  if (crossbar_local_max_saturation < 0 || crossbar_local_max_saturation > 255) return fail("crossbar_local_max_saturation: must be in [0, 255]");
  if (crossbar_local_min_value < 0 || crossbar_local_min_value > 255) return fail("crossbar_local_min_value: must be in [0, 255]");
  return true;
}

namespace {

struct Candidate {
  Segment2 n;  // normalized plane
};

// Angle (deg, [0, 90]) between a normalized-plane segment and the world vertical through its midpoint.
double AngleToVertical(const Segment2& s, const Eigen::Vector3d& up_in_camera) {
  const Eigen::Vector2d m = s.Midpoint();
  Eigen::Vector2d w;
  if (std::abs(up_in_camera.z()) > 1e-9) {
    // Vertical lines meet at the vanishing point (ux/uz, uy/uz).
    w = Eigen::Vector2d(up_in_camera.x() / up_in_camera.z(), up_in_camera.y() / up_in_camera.z()) - m;
  } else {
    w = up_in_camera.head<2>();
  }
  if (w.norm() < 1e-12) return 90.0;
  return AngleDiffDeg(s, Segment2{Eigen::Vector2d::Zero(), w});
}

// Walks from a candidate's lower end further down its line while the post continues: white in the
// mask, or unsaturated and at least as bright as 70 % of the candidate itself (a post's foot in
// shadow drops out of the white range first; grass is saturated), across gaps up to max_gap px, +-1 px sideways, at most max_steps px.
// Hough often finds only the upper part of a post, and the base is what the rejections and the ego
// position need. With the ends swapped it walks up from the top instead.
Eigen::Vector2d ExtendDown(const cv::Mat& white, const cv::Mat& value, const cv::Mat& saturation, const Eigen::Vector2d& bottom,
                           const Eigen::Vector2d& top, int max_gap, int max_saturation, int max_steps = 400) {
  const Eigen::Vector2d d = bottom - top;
  const double n = d.norm();
  if (n < 1e-9) return bottom;
  const Eigen::Vector2d step = d / n;
  auto inside = [&](const Eigen::Vector2d& q) {
    return q.x() >= 1 && q.y() >= 0 && q.x() < white.cols - 1 && q.y() < white.rows;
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

// The width in the image of a post standing at base_m: across the view ray, through the lens (at
// the image's edge the 150 deg lens shows it much narrower than fx * diameter / distance).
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

// Ten points along base..top (the middles of ten equal pieces): at how many of those `test` can
// judge (it returns nullopt where it cannot) it holds.
struct Tally {
  int held = 0, seen = 0;
};
template <typename Test>
Tally TallyAlong(const Eigen::Vector2d& base_px, const Eigen::Vector2d& top_px, Test&& test) {
  Tally t;
  for (int k = 0; k < 10; ++k) {
    const std::optional<bool> r = test(Eigen::Vector2d(base_px + (top_px - base_px) * ((k + 0.5) / 10.0)));
    if (!r) continue;
    ++t.seen;
    t.held += *r;
  }
  return t;
}

// The share of ten points along base..top where the image across the candidate shows a bright bar
// as wide as the post: some centre within +-width of the line whose V, there and at +-(width/2 - 1),
// is at least `contrast` above V at +-(width/2 + 2) on both sides. A net's thin grey back frame, a
// board's edge (bright on one side only) and a robot's torso (far wider) are no such bar.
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

// How clearly a painted line crosses the ground ring around a post's base: the second brightest
// ring point's V over the ring's median (the line crosses the ring twice, beside the post); -1 when
// too little of the ring is field.
int LineAtBase(const FrameContext& ctx, const Eigen::Vector2d& base_m, const Eigen::Vector2d& base_px,
                const Eigen::Vector2d& top_px, double width_px, const GoalPostOptions& o) {
  const Segment2 axis{base_px, top_px};
  // Far away the ring shrinks to a few pixels: keep it at least 6 px across the ground's image.
  const double m_per_px = o.post_diameter_m / std::max(width_px, 1e-6);
  const double radius = std::max(o.base_line_radius_m, 6.0 * m_per_px);
  std::vector<int> values;
  for (int k = 0; k < 32; ++k) {
    const double a = 2 * M_PI * k / 32;
    const auto px = ctx.projection.EgoToPixel({base_m.x() + radius * std::cos(a), base_m.y() + radius * std::sin(a), 0.0});
    if (!px || !ctx.projection.camera().model().InImage(*px)) continue;
    if (DistanceToSegment(*px, axis) < width_px) continue;  // the post (or a leg) itself
    const cv::Point p(cvRound(px->x()), cvRound(px->y()));
    if (ctx.green_mask.at<uint8_t>(p) == 0 && ctx.white_mask.at<uint8_t>(p) == 0) continue;  // not field (a foot, a shadow)
    if (!ctx.field_mask.empty() && ctx.field_mask.at<uint8_t>(p) == 0) continue;  // beyond the field's boundary (the hall's floor)
    values.push_back(ctx.planes[2].at<uint8_t>(p));
  }
  if (values.size() < 8) return -1;
  std::vector<int> sorted = values;
  std::nth_element(sorted.begin(), sorted.begin() + static_cast<long>(sorted.size() / 2), sorted.end());
  const int median = sorted[sorted.size() / 2];
  std::nth_element(sorted.begin(), sorted.end() - 2, sorted.end());
  return sorted[sorted.size() - 2] - median;
}

// How surely a straight painted line runs through a post's base, across the line of sight: the
// largest t statistic, over directions at least line_through_min_angle_deg from the line of sight
// and offsets of up to 5 cm, of "V on the line minus V 0.12 m to either side" (the smaller of the
// two, per sample) along line_through_length_m on each side of the post. A far goal line is one
// pixel high and a few levels over noisy grass: single pixels on a ring rarely show it, up to 64
// along it do. Samples off the field (a foot, the net's floor) and on the post are skipped; 0 when
// fewer than 8 remain. Returns as soon as a line reaches `enough`.
double LineThroughBase(const FrameContext& ctx, const Eigen::Vector2d& base_m, const Eigen::Vector2d& base_px, double width_px,
                       const GoalPostOptions& o, double enough) {
  const Projection& proj = ctx.projection;
  const auto& model = proj.camera().model();
  const cv::Mat& value = ctx.planes[2];
  // The ground's local image Jacobian at the base gives each direction's image direction and scale.
  constexpr double kStep = 0.05;
  const auto p0 = proj.EgoToPixel({base_m.x(), base_m.y(), 0.0});
  const auto px = proj.EgoToPixel({base_m.x() + kStep, base_m.y(), 0.0});
  const auto py = proj.EgoToPixel({base_m.x(), base_m.y() + kStep, 0.0});
  if (!p0 || !px || !py || base_m.norm() < 1e-6) return 0.0;
  Eigen::Matrix2d jacobian;
  jacobian << (*px - *p0) / kStep, (*py - *p0) / kStep;
  const Eigen::Vector2d sight = base_m.normalized();
  const double max_cos = std::cos(o.line_through_min_angle_deg * M_PI / 180.0);
  const auto field = [&](int u, int v) { return ctx.green_mask.at<uint8_t>(v, u) != 0 || ctx.white_mask.at<uint8_t>(v, u) != 0; };
  double best = 0.0;
  for (int k = 0; k < 36; ++k) {
    const double angle = M_PI * k / 36;
    const Eigen::Vector2d dir(std::cos(angle), std::sin(angle)), normal(-dir.y(), dir.x());
    if (std::abs(dir.dot(sight)) > max_cos) continue;
    Eigen::Vector2d dir_px = jacobian * dir;
    const double length_px = dir_px.norm() * o.line_through_length_m;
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

// Is a crossbar endpoint near where the top of a post standing at base3 would be?
bool CrossbarNear(const std::vector<Eigen::Vector2d>& crossbar_ends_px, const Projection& proj, const Eigen::Vector3d& base3,
                  const Eigen::Vector2d& base_px, const GoalPostOptions& o) {
  const auto top_px = proj.EgoToPixel(base3 + Eigen::Vector3d(0, 0, o.goal_height_m));
  if (!top_px) return false;
  const double radius = o.crossbar_search_ratio * (*top_px - base_px).norm();
  return std::any_of(crossbar_ends_px.begin(), crossbar_ends_px.end(),
                     [&](const Eigen::Vector2d& e) { return (e - *top_px).norm() < radius; });
}

// The white run across row p.y that holds p, or starts within `reach` px of it: [first, last]
// columns; nullopt when there is no white there.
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

// The horizontal shift from a candidate onto the middle of its post: to the middle of the white
// run across the post a fifth of the way from base to top (at the bottom row the goal line's white
// joins the run), found within ceil(width_px) + 2 px; nullopt when there is no such run or it is
// wider than twice the post's width (+2 px).
std::optional<double> ShiftToPostMiddle(const cv::Mat& white, const Eigen::Vector2d& base_px, const Eigen::Vector2d& top_px,
                                        double width_px) {
  const Eigen::Vector2d probe = base_px + 0.2 * (top_px - base_px);
  const auto run = WhiteRunAcross(white, probe, static_cast<int>(std::ceil(width_px)) + 2);
  if (!run || run->second - run->first + 1 > 2.0 * width_px + 2) return std::nullopt;
  return run->first + 0.5 * (run->second - run->first) - probe.x();
}

// A candidate often lies on one edge of its post: move a check point `shift` px into the post,
// towards the side with more white (within r px), so the hue check looks at the post and not at
// what is behind it.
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

}  // namespace

Eigen::Vector2d WalkToPostBase(const cv::Mat& white, const cv::Mat& value, const cv::Mat& saturation, const Eigen::Vector2d& bottom_px,
                               const Eigen::Vector2d& top_px, const std::function<std::optional<double>(const Eigen::Vector2d&)>& width_px_at,
                               const GoalPostOptions& o) {
  const Eigen::Vector2d base = ExtendDown(white, value, saturation, bottom_px, top_px, o.base_search_gap_px, o.extend_max_saturation);
  if (!o.recentre_base || !width_px_at) return base;
  const auto w = width_px_at(base);
  if (!w) return base;
  const auto to_middle = ShiftToPostMiddle(white, base, top_px, *w);
  if (!to_middle) return base;
  const double shift = std::clamp(*to_middle, -*w, *w);
  if (std::abs(shift) < 1.0) return base;
  const Eigen::Vector2d offset(shift, 0.0);
  const Eigen::Vector2d lower =
      ExtendDown(white, value, saturation, base + offset, top_px + offset, o.base_search_gap_px, o.extend_max_saturation);
  // Kept only when it is lower, by more than two pixels along the post.
  const Eigen::Vector2d down = base - top_px;
  return (lower - base).dot(down) > down.norm() * 2.0 ? lower : base;
}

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
      if (hsv_planes[2].at<uint8_t>(v, u) < o.hue_value_min) continue;
      ++lit;
      const cv::Vec3b& bgr = bgr_image.at<cv::Vec3b>(v, u);
      b_sum += bgr[0];
      g_sum += bgr[1];
      r_sum += bgr[2];
      const int s_uv = sat.at<uint8_t>(v, u);
      // Sensor noise saturates single pixels of a grey post in dim light: a hue counts only on
      // clearly coloured pixels, and the window's mean colour decides the rest.
      if (s_uv < 2 * o.hue_saturation_min) continue;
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
  return mean_saturation >= o.hue_saturation_min || coloured > o.hue_coloured_fraction * total ||
         (coloured >= 2 && h_max - h_min > 20);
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

GoalPostResult DetectGoalPosts(const FrameContext& ctx, const GoalPostOptions& o) {
  GoalPostResult out;
  const cv::Mat& white_mask = ctx.white_relative_mask.empty() ? ctx.white_mask : ctx.white_relative_mask;
  const Projection& proj = ctx.projection;
  const Camera& cam = proj.camera();
  // Posts stand on the field with their tops above it: search the columns of the field's bounding
  // box, from the image top down to its bottom, at 1/scale resolution.
  const cv::Rect image(0, 0, white_mask.cols, white_mask.rows);
  cv::Rect roi = image;
  if (!ctx.field_polygon.empty()) {
    const cv::Rect f = cv::boundingRect(ctx.field_polygon);
    int bottom = f.y + f.height + 8;
    // With a pose, nothing lower than the ground 0.4 m around the robot can be a post's base.
    if (ctx.frame.has_pose) {
      int lowest = -1;
      for (int k = 0; k < 24; ++k) {
        const double a = 2 * M_PI * k / 24;
        const auto px = ctx.projection.EgoToPixel({0.4 * std::cos(a), 0.4 * std::sin(a), 0.0});
        if (px && px->x() >= 0 && px->x() < image.width) lowest = std::max(lowest, static_cast<int>(px->y()));
      }
      if (lowest >= 0) bottom = std::min(bottom, lowest + 8);
    }
    roi = cv::Rect(f.x - 8, 0, f.width + 16, bottom) & image;
  }
  // Candidates: Hough segments (in the normalized plane) of the white mask and, for crossbars
  // only, of the locally bright mask; both at 1/scale resolution over roi.
  std::vector<cv::Vec4i> segments, crossbar_segments;
  if (roi.area() > 0) {
    const int k = o.scale;
    const cv::Size small(std::max(1, roi.width / k), std::max(1, roi.height / k));
    cv::Mat white, value, value_edges;
    if (k > 1) {
      cv::resize(white_mask(roi), white, small, 0, 0, cv::INTER_AREA);
      cv::threshold(white, white, 127, 255, cv::THRESH_BINARY);
      cv::resize(ctx.planes[2](roi), value, small, 0, 0, cv::INTER_AREA);
    } else {
      white = white_mask(roi);
      value = ctx.planes[2](roi);
    }
    // A white post in front of a white wall leaves no edge in the white mask, but a step in
    // brightness: the V channel's edges that lie on or next to the mask's pixels count too.
    if (o.value_edges) cv::Canny(value, value_edges, o.value_canny_low, o.value_canny_high, 3, true);
    // Hough over a mask at 1/scale whose rows are the region's first mask.rows rows (all of them,
    // or the band above the horizon); segments come back in full-resolution image pixels.
    auto hough = [&](const cv::Mat& mask, std::vector<cv::Vec4i>& found_px) {
      cv::Mat edges;
      cv::Canny(mask, edges, 50, 150, 3);
      if (o.value_edges) {
        cv::Mat near_mask, on_mask;
        cv::dilate(mask, near_mask, cv::getStructuringElement(cv::MORPH_RECT, {3, 3}));
        cv::bitwise_and(value_edges.rowRange(0, mask.rows), near_mask, on_mask);
        edges |= on_mask;
      }
      // Hough per vertical strip: in one global accumulator every edge pixel of a column votes for
      // that column's vertical, and a short thin post loses its pixels to walks started elsewhere.
      const int strip = std::max(16, o.strip_px / k), overlap = std::max(4, 12 / k);
      for (int x0 = 0; x0 < edges.cols; x0 += strip) {
        const cv::Rect band = cv::Rect(x0 - overlap, 0, strip + 2 * overlap, edges.rows) & cv::Rect(0, 0, edges.cols, edges.rows);
        std::vector<cv::Vec4i> found;
        ProbabilisticHough(edges(band), found, 1.0, M_PI / 180.0, static_cast<int>(o.hough_threshold), o.hough_min_length_px / k,
                           o.hough_max_gap_px / k);
        for (cv::Vec4i s : found) {
          for (int i = 0; i < 4; i += 2) {
            s[i] = (s[i] + band.x) * k + k / 2 + roi.x;
            s[i + 1] = s[i + 1] * k + k / 2 + roi.y;
          }
          found_px.push_back(s);
        }
      }
    };
    hough(white, segments);
    // With the camera lower than the crossbar, every crossbar is above the horizon: search only
    // down to the horizon's lowest point over the region (plus a margin); none when it is above
    // the image.
    int rows = 0;
    // Without a pose the field's far edge stands in for the horizon: every crossbar stands above
    // it, so search down to the lowest point of the field's top edge over the region.
    if (o.crossbar_local_contrast > 0 && !ctx.frame.has_pose && !ctx.field_mask.empty()) {
      int lowest_top = -1;
      for (int u = roi.x; u < roi.x + roi.width; u += 4) {
        int v = 0;
        while (v < ctx.field_mask.rows && ctx.field_mask.at<uint8_t>(v, u) == 0) ++v;
        if (v < ctx.field_mask.rows) lowest_top = std::max(lowest_top, v);
      }
      if (lowest_top >= 0) rows = std::clamp(static_cast<int>(std::ceil((lowest_top + 8.0 - roi.y) / k)), 0, small.height);
    }
    if (o.crossbar_local_contrast > 0 && ctx.frame.has_pose) {
      rows = small.height;
      const Eigen::Vector3d eye = proj.camera_position_in_ego();
      if (eye.z() < o.goal_height_m) {
        double lowest = -1e9;
        bool seen = false;
        for (int a = 0; a < 72; ++a) {
          const double t = 2 * M_PI * a / 72;
          const auto px = proj.EgoToPixel({eye.x() + 1000.0 * std::cos(t), eye.y() + 1000.0 * std::sin(t), eye.z()});
          if (!px || px->x() < roi.x || px->x() >= roi.x + roi.width) continue;
          seen = true;
          lowest = std::max(lowest, px->y());
        }
        if (seen) rows = std::clamp(static_cast<int>(std::ceil((lowest + 8.0 - roi.y) / k)), 0, small.height);
      }
    }
    if (rows > 0) {
      const int window = std::max(3, (o.crossbar_local_window_px / k) | 1);
      // The mean needs the window's half below the last row searched.
      const int margin_rows = std::min(small.height, rows + window / 2 + 1);
      cv::Mat band_value = value.rowRange(0, margin_rows), saturation, mean, above, local;
      if (k > 1) cv::resize(ctx.planes[1](roi), saturation, small, 0, 0, cv::INTER_AREA);
      else saturation = ctx.planes[1](roi);
      cv::blur(band_value, mean, cv::Size(window, window));
      cv::subtract(band_value, mean, above, cv::noArray(), CV_16S);
      local = (above >= o.crossbar_local_contrast) & (saturation.rowRange(0, margin_rows) <= o.crossbar_local_max_saturation) &
              (band_value >= o.crossbar_local_min_value);
      hough(local.rowRange(0, rows), crossbar_segments);
    }
  }
  const bool posed = ctx.frame.has_pose;
  // Without a pose "up" is the image's up: the vanishing point at infinity above the image.
  const Eigen::Vector3d up = posed ? Eigen::Vector3d(proj.camera_from_ego().linear() * Eigen::Vector3d::UnitZ())
                                   : Eigen::Vector3d(0.0, -1.0, 0.0);

  std::vector<Segment2> vertical, horizontal;
  auto normalized = [&](const cv::Vec4i& s) -> std::optional<Segment2> {
    const auto a = cam.PixelToNormalized({s[0], s[1]});
    const auto b = cam.PixelToNormalized({s[2], s[3]});
    if (!a || !b) return std::nullopt;
    return Segment2{*a, *b};
  };
  for (const cv::Vec4i& s : segments) {
    const auto n = normalized(s);
    if (!n) continue;
    const double angle = AngleToVertical(*n, up);
    if (angle <= o.max_vertical_angle_deg) vertical.push_back(*n);
    else if (angle >= o.min_horizontal_angle_deg) horizontal.push_back(*n);
  }
  for (const cv::Vec4i& s : crossbar_segments)
    if (const auto n = normalized(s); n && AngleToVertical(*n, up) >= o.min_horizontal_angle_deg) horizontal.push_back(*n);
  vertical = MergeAll(vertical, o.merge);
  horizontal = MergeAll(horizontal, o.merge);
  out.vertical_candidates = static_cast<int>(vertical.size());
  out.horizontal_candidates = static_cast<int>(horizontal.size());
  std::vector<Eigen::Vector2d> crossbar_ends_px;
  for (const Segment2& h : horizontal)
    for (const Eigen::Vector2d& e : {h.a, h.b})
      if (const auto p = cam.NormalizedToPixel(e)) crossbar_ends_px.push_back(*p);

  const cv::Mat& field = ctx.field_mask;
  // Within base_field_margin_px of the field mask (the mask dilated by a square, tested only where
  // a candidate's base is).
  auto near_field = [&](const Eigen::Vector2d& p) {
    const int m = o.base_field_margin_px;
    const cv::Point c(cvRound(std::clamp(p.x(), 0.0, field.cols - 1.0)), cvRound(std::clamp(p.y(), 0.0, field.rows - 1.0)));
    const cv::Rect window = cv::Rect(c.x - m, c.y - m, 2 * m + 1, 2 * m + 1) & cv::Rect(0, 0, field.cols, field.rows);
    return cv::countNonZero(field(window)) > 0;
  };

  struct Post {
    GoalPostDetection d;
    double length_n;
  };
  std::vector<Post> posts;
  for (const Segment2& s : vertical) {
    // The bottom is the end whose ray points lower (without a pose: lower in the image).
    const bool a_lower = posed ? proj.NormalizedToRay(s.a)->z() < proj.NormalizedToRay(s.b)->z() : s.a.y() > s.b.y();
    Eigen::Vector2d bottom_n = a_lower ? s.a : s.b;
    Eigen::Vector2d top_n = a_lower ? s.b : s.a;
    auto base_px = cam.NormalizedToPixel(bottom_n);
    auto top_px = cam.NormalizedToPixel(top_n);
    if (!base_px || !top_px) continue;
    if (o.base_search_gap_px > 0) {
      // The post's width at the first base, for the walk down its middle (needs the ground).
      auto width_at = [&](const Eigen::Vector2d& base) -> std::optional<double> {
        if (!posed) return std::nullopt;
        const auto g = proj.PixelToGround(base, o.max_distance_m + 1.0);
        if (!g) return std::nullopt;
        return PostWidthPx(proj, *g, o.post_diameter_m);
      };
      base_px = WalkToPostBase(white_mask, ctx.planes[2], ctx.planes[1], *base_px, *top_px, width_at, o);
      if (const auto n = cam.PixelToNormalized(*base_px)) bottom_n = *n;
    }
    if (o.grass_on_axis_px > 0) {
      if (const auto cut = EndAtGrass(ctx.green_mask, *top_px, *base_px, o.grass_on_axis_px, o.grass_half_width_px)) {
        base_px = *cut;
        if (const auto n = cam.PixelToNormalized(*base_px)) bottom_n = *n;
      }
    }
    auto reject = [&](const char* why) { out.rejected.push_back({*base_px, *top_px, why}); };
    // Base inside the field.
    if (field.empty() || !cam.model().InImage(*base_px) || !near_field(*base_px)) {
      reject("base outside the field");
      continue;
    }
    double length_n = s.Length();
    Eigen::Vector2d base_m(0.0, 0.0);
    double width_px = 0.0;  // the post's width in the image at its base (with a pose)
    if (posed) {
      const auto base = proj.NormalizedToPlane(bottom_n, 0.0, o.max_distance_m + 1.0);
      if (!base) {
        reject("base above the horizon");
        continue;
      }
      base_m = base->head<2>();
      const double distance = base_m.norm();
      if (distance > o.max_distance_m) {
        reject("base too far");
        continue;
      }
      // Length against the post expected at that distance: full, and as far as it is in the image.
      const Eigen::Vector3d base3(base_m.x(), base_m.y(), 0.0);
      const auto top_expected_n = proj.EgoToNormalized(base3 + Eigen::Vector3d(0, 0, o.goal_height_m));
      if (!top_expected_n) continue;
      // Hough often finds only part of a post (its top against a white wall, its middle crossed by
      // the net): walk on up it, at most to the top of a post standing at this base.
      if (o.extend_up) {
        if (const auto top_expected_px = cam.NormalizedToPixel(*top_expected_n)) {
          const int steps = static_cast<int>((*top_expected_px - *base_px).norm() - (*top_px - *base_px).norm());
          if (steps > 0) {
            const Eigen::Vector2d up_px =
                ExtendDown(white_mask, ctx.planes[2], ctx.planes[1], *top_px, *base_px, o.base_search_gap_px, o.extend_max_saturation, steps);
            if (const auto n = cam.PixelToNormalized(up_px)) {
              top_px = up_px;
              top_n = *n;
            }
          }
        }
        length_n = (top_n - bottom_n).norm();
      }
      const double full_n = (*top_expected_n - bottom_n).norm();
      double visible_n = 0.0;
      for (int k = 1; k <= 24; ++k) {
        const Eigen::Vector2d q = bottom_n + (*top_expected_n - bottom_n) * (k / 24.0);
        const auto q_px = cam.NormalizedToPixel(q);
        if (!q_px || !cam.model().InImage(*q_px)) break;
        visible_n = full_n * k / 24.0;
      }
      if (length_n < o.min_length_ratio * std::max(visible_n, 1e-9)) {
        reject("too short for its distance");
        continue;
      }
      if (length_n > o.max_length_ratio * full_n) {
        if (!o.trim_long) {
          reject("too long for its distance");
          continue;
        }
        // The candidate ran on up past the crossbar (into a white wall above the goal): keep its
        // base, cut it at the expected top, and let the tests that follow judge it.
        const Eigen::Vector2d cut_n = bottom_n + (top_n - bottom_n) * (full_n / length_n);
        const auto cut_px = cam.NormalizedToPixel(cut_n);
        if (!cut_px) {
          reject("too long for its distance");
          continue;
        }
        top_n = cut_n;
        top_px = *cut_px;
        length_n = full_n;
      }
      // Top above the horizon, unless the image edge cut the post short.
      const bool top_at_edge = !cam.model().InImage(*top_px, 4.0);
      // How high the top is: the top ray's closest approach to the vertical through the base.
      if (!top_at_edge) {
        const double height = proj.HeightAboveNormalized(base_m, top_n).value_or(0.0);
        // A post seen only in part (its top lost against a white wall or in the dark) still has
        // its crossbar: one found near the expected top rescues it.
        if (height < o.min_height_ratio * o.goal_height_m && !CrossbarNear(crossbar_ends_px, proj, base3, *base_px, o)) {
          reject("top too low for a post (a robot?)");
          continue;
        }
      }
      if (!top_at_edge && proj.NormalizedToRay(top_n)->z() <= 0.0) {
        reject("top below the horizon");
        continue;
      }
      width_px = PostWidthPx(proj, base_m, o.post_diameter_m);
      // The segment may run along one side of the post: the ring is centred on the post's middle.
      bool line_at_base = !o.require_line_at_base;
      Eigen::Vector2d centre_px = *base_px, centre_m = base_m;
      if (!line_at_base) {
        if (const auto to_middle = ShiftToPostMiddle(white_mask, *base_px, *top_px, width_px); to_middle) {
          const Eigen::Vector2d c(base_px->x() + *to_middle, base_px->y());
          if (const auto g = proj.PixelToGround(c, o.max_distance_m + 1.0)) {
            centre_px = c;
            centre_m = *g;
          }
        }
        // A painted line crosses the ring clearly, or faintly where the field-line stage found one.
        const int contrast = LineAtBase(ctx, centre_m, centre_px, *top_px + (centre_px - *base_px), width_px, o);
        line_at_base = contrast >= o.base_line_contrast ||
                       (contrast >= o.found_line_contrast &&
                        std::any_of(ctx.field_lines_m.begin(), ctx.field_lines_m.end(),
                                    [&](const Segment2& l) { return DistanceToSegment(centre_m, l) < o.base_on_found_line_m; }));
      }
      // Else a line through the base: it costs more than the cheap tests below, so it is looked for last.
      if (!line_at_base && !(o.line_through_min_t > 0)) {
        reject("no field line at the base (a net frame?)");
        continue;
      }
      // A post stands on the field: just under its base there is grass or the painted line, not
      // the grey leg of a white robot whose body the candidate ran down.
      if (o.min_field_under_base > 0) {
        const int half = std::max(1, static_cast<int>(std::lround(0.5 * width_px)));
        const int u0 = cvRound(base_px->x()), v0 = cvRound(base_px->y());
        int under = 0, field_under = 0;
        for (int v = v0 + 2; v <= v0 + 5 && v < ctx.green_mask.rows; ++v)
          for (int u = std::max(0, u0 - half); u <= std::min(ctx.green_mask.cols - 1, u0 + half); ++u) {
            ++under;
            field_under += (ctx.green_mask.at<uint8_t>(v, u) | white_mask.at<uint8_t>(v, u)) != 0;
          }
        if (under > 0 && field_under < o.min_field_under_base * under) {
          reject("not standing on the field (a robot's body?)");
          continue;
        }
      }
      // Beyond crossbar_distance_m a crossbar must be near the post's top.
      if (distance > o.crossbar_distance_m) {
        if (!CrossbarNear(crossbar_ends_px, proj, base3, *base_px, o)) {
          reject("no crossbar near the top");
          continue;
        }
      }
      if (!line_at_base && LineThroughBase(ctx, centre_m, centre_px, width_px, o, o.line_through_min_t) < o.line_through_min_t) {
        reject("no field line at the base (a net frame?)");
        continue;
      }
    } else {
      if ((*top_px - *base_px).norm() < o.no_pose_min_length_px) {
        reject("too short");
        continue;
      }
      // The top stands above the field's edge (the horizon's stand-in).
      const cv::Point top(cvRound(std::clamp(top_px->x(), 0.0, field.cols - 1.0)), cvRound(std::clamp(top_px->y(), 0.0, field.rows - 1.0)));
      if (ctx.field_mask.at<uint8_t>(top) != 0) {
        reject("top inside the field");
        continue;
      }
      // A post stands at the field's far edge and rises above it: most of its length is outside
      // the field (a line painted on the field, near-vertical in the image, lies inside it).
      if (o.no_pose_min_above_field > 0) {
        const Tally outside = TallyAlong(*base_px, *top_px, [&](const Eigen::Vector2d& q) -> std::optional<bool> {
          const int u = cvRound(q.x()), v = cvRound(q.y());
          if (u < 0 || v < 0 || u >= field.cols || v >= field.rows) return std::nullopt;
          return field.at<uint8_t>(v, u) == 0;
        });
        if (outside.seen > 0 && outside.held < o.no_pose_min_above_field * outside.seen) {
          reject("mostly inside the field (a painted line?)");
          continue;
        }
      }
      // No distance to judge the length by: the goal's crossbar must be there instead.
      if (o.no_pose_require_crossbar) {
        const double radius = o.crossbar_search_ratio * (*top_px - *base_px).norm();
        const bool crossbar = std::any_of(crossbar_ends_px.begin(), crossbar_ends_px.end(),
                                          [&](const Eigen::Vector2d& e) { return (e - *top_px).norm() < radius; });
        if (!crossbar) {
          reject("no crossbar near the top");
          continue;
        }
      }
    }
    // Hue homogeneity: white robots have coloured parts, posts do not.
    // The window stays inside the post: its half-size and the shift into the post follow the
    // post's expected width in the image (without a pose: the configured window).
    int window = o.hue_window_px, shift = o.hue_window_px;
    if (posed) {
      // (Still fx * diameter / distance, not width_px through the lens: that would change detections.)
      const double pinhole_width_px = cam.model().fx() * o.post_diameter_m / std::max(0.3, base_m.norm());
      window = std::clamp(static_cast<int>(0.3 * pinhole_width_px), 1, o.hue_window_px);
      shift = std::clamp(static_cast<int>(std::lround(0.5 * pinhole_width_px)), 1, 3 * o.hue_window_px);
    }
    int changes = 0;
    for (int k = 0; k < o.hue_points; ++k) {
      const Eigen::Vector2d q = bottom_n + (top_n - bottom_n) * ((k + 0.5) / o.hue_points);
      const auto q_px = cam.NormalizedToPixel(q);
      if (q_px && cam.model().InImage(*q_px) && WindowShowsColour(ctx.frame.bgr, ctx.planes, IntoThePost(white_mask, cv::Point(cvRound(q_px->x()), cvRound(q_px->y())), shift, window + shift), window, o)) ++changes;
    }
    if (changes > o.max_hue_changes) {
      reject("hue not homogeneous (a white robot?)");
      continue;
    }
    // Without a pose the crossbar test has made the candidate span the post from base to crossbar:
    // its width is its length times the post's diameter over the goal's height.
    if (!posed && o.no_pose_bar_test)
      width_px = std::max(2.0, (*top_px - *base_px).norm() * o.post_diameter_m / o.goal_height_m);
    if ((posed || o.no_pose_bar_test) && o.min_bar_fraction > 0 &&
        BarFraction(ctx.planes[2], cam, *base_px, *top_px, width_px, o.bar_contrast) < o.min_bar_fraction) {
      reject("not a bright bar as wide as a post");
      continue;
    }
    Post p;
    p.d.base_px = *base_px;
    p.d.top_px = *top_px;
    p.d.base_m = base_m;
    p.length_n = length_n;
    posts.push_back(p);
  }
  // The two sides of a near post can survive merging as two candidates: keep one per base.
  std::sort(posts.begin(), posts.end(), [](const Post& a, const Post& b) { return a.length_n > b.length_n; });
  std::vector<Eigen::Vector2d> kept_m;
  for (const Post& p : posts) {
    const bool duplicate = std::any_of(out.posts.begin(), out.posts.end(), [&](const GoalPostDetection& k) {
      return posed ? (k.base_m - p.d.base_m).norm() < o.duplicate_distance_m : (k.base_px - p.d.base_px).norm() < o.duplicate_distance_px;
    });
    if (duplicate) continue;
    kept_m.push_back(p.d.base_m);
    out.posts.push_back(p.d);
  }
  // The back frame: of two posts goal_depth apart, drop the farther.
  if (posed) {
    std::vector<GoalPostDetection> front;
    for (const GoalPostDetection& p : out.posts) {
      const bool behind = std::any_of(out.posts.begin(), out.posts.end(), [&](const GoalPostDetection& q) {
        const double gap = (q.base_m - p.base_m).norm();
        return gap >= o.back_frame_min_m && gap <= o.back_frame_max_m && q.base_m.norm() < p.base_m.norm();
      });
      if (!behind) front.push_back(p);
    }
    out.posts = std::move(front);
    // The goal mouth: between two posts a goal's width apart there is only net and back frame.
    if (o.goal_mouth_rule && out.posts.size() > 2) {
      std::vector<bool> inside(out.posts.size(), false);
      for (size_t i = 0; i < out.posts.size(); ++i)
        for (size_t j = i + 1; j < out.posts.size(); ++j) {
          const Eigen::Vector2d a = out.posts[i].base_m, ab = out.posts[j].base_m - a;
          if (std::abs(ab.norm() - o.goal_width_m) > 0.25 * o.goal_width_m) continue;
          for (size_t k = 0; k < out.posts.size(); ++k) {
            if (k == i || k == j) continue;
            const Eigen::Vector2d ak = out.posts[k].base_m - a;
            const double t = ak.dot(ab) / ab.squaredNorm();
            const double off = std::abs(ak.x() * ab.y() - ak.y() * ab.x()) / ab.norm();
            if (t > 0.1 && t < 0.9 && off < o.back_frame_max_m + 0.5) inside[k] = true;
          }
        }
      std::vector<GoalPostDetection> kept;
      for (size_t k = 0; k < out.posts.size(); ++k) {
        if (inside[k]) out.rejected.push_back({out.posts[k].base_px, out.posts[k].top_px, "inside a goal's mouth (net or back frame)"});
        else kept.push_back(out.posts[k]);
      }
      out.posts = std::move(kept);
    }
    kept_m.clear();
    for (const GoalPostDetection& p : out.posts) kept_m.push_back(p.base_m);
  }
  // Eq. (3) needs the posts' ground distance for n = 2; without a pose that case takes n = 1's 3/4.
  const double probability = posed || kept_m.size() != 2 ? GoalPostProbability(kept_m, o.goal_width_m) : 0.75;
  for (auto& p : out.posts) p.probability = probability;
  return out;
}

int DropPostsOnRobots(std::vector<GoalPostDetection>& posts, const std::vector<ObstacleDetection>& robots,
                      const Projection& proj, const GoalPostOptions& o) {
  if (o.on_robot_margin_px < 0) return 0;
  // Each robot's body in the image: from its feet straight up to robot_height_m (through the
  // lens, so it leans as the robot does at the image's sides), as wide as its feet or its arms.
  struct Body {
    Segment2 axis;
    double half_width, distance;
    Eigen::Vector4d box;
  };
  std::vector<Body> bodies;
  for (const ObstacleDetection& r : robots) {
    const auto top = proj.EgoToPixel({r.ego_m.x(), r.ego_m.y(), o.robot_height_m});
    const Eigen::Vector2d foot(r.box_px[0] + 0.5 * r.box_px[2], r.box_px[1] + r.box_px[3]);
    // As wide as its feet plus the margin, or as its shoulders and arms (robot_half_width_m each
    // side, at half its height), whichever is wider.
    double half_width = 0.5 * r.box_px[2] + o.on_robot_margin_px;
    const double d = std::max(0.3, r.ego_m.norm());
    const Eigen::Vector2d side = Eigen::Vector2d(-r.ego_m.y(), r.ego_m.x()) / d * o.robot_half_width_m;
    const auto a = proj.EgoToPixel({r.ego_m.x() + side.x(), r.ego_m.y() + side.y(), 0.5 * o.robot_height_m});
    const auto b = proj.EgoToPixel({r.ego_m.x() - side.x(), r.ego_m.y() - side.y(), 0.5 * o.robot_height_m});
    if (a && b) half_width = std::max(half_width, 0.5 * (*a - *b).norm());
    bodies.push_back({{foot, top.value_or(Eigen::Vector2d(foot.x(), -1e6))}, half_width, r.ego_m.norm(), r.box_px});
  }
  auto on_a_robot = [&](const GoalPostDetection& p) {
    return std::any_of(bodies.begin(), bodies.end(), [&](const Body& b) {
      const double m = o.on_robot_margin_px;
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
