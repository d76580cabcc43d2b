#include "vision/detectors/goal_posts/candidates.h"

#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>

#include "vision/detectors/probabilistic_hough.h"

namespace sv::vision::goal_posts {

namespace {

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

// The columns of the field's bounding box (+-8 px), from the image top down to its bottom (+8 px);
// with a pose no lower than the ground 0.4 m around the robot (+8 px). The whole image without a
// field polygon.
cv::Rect SearchRegion(const FrameContext& ctx, const cv::Size& size) {
  const cv::Rect image(0, 0, size.width, size.height);
  if (ctx.field_polygon.empty()) return image;
  const cv::Rect f = cv::boundingRect(ctx.field_polygon);
  int bottom = f.y + f.height + 8;
  if (ctx.frame.has_pose) {
    int lowest = -1;
    for (int k = 0; k < 24; ++k) {
      const double a = 2 * M_PI * k / 24;
      const auto px = ctx.projection.EgoToPixel({0.4 * std::cos(a), 0.4 * std::sin(a), 0.0});
      if (px && px->x() >= 0 && px->x() < image.width) lowest = std::max(lowest, static_cast<int>(px->y()));
    }
    if (lowest >= 0) bottom = std::min(bottom, lowest + 8);
  }
  return cv::Rect(f.x - 8, 0, f.width + 16, bottom) & image;
}

// Hough over `mask` (at 1/scale; its rows are the region's first mask.rows rows: all of them, or
// the band above the horizon) per vertical strip, its Canny edges joined by those of
// `value_edges` next to the mask's pixels (when not empty); segments in full-resolution pixels.
// Per strip because in one global accumulator every edge pixel of a column votes for that
// column's vertical, and a short thin post loses its pixels to walks started elsewhere.
void HoughInStrips(const cv::Mat& mask, const cv::Mat& value_edges, const cv::Rect& roi, const GoalPostCandidateOptions& o,
                   std::vector<cv::Vec4i>& found_px) {
  const int k = o.scale;
  cv::Mat edges;
  cv::Canny(mask, edges, 50, 150, 3);
  if (o.value_edges) {
    cv::Mat near_mask, on_mask;
    cv::dilate(mask, near_mask, cv::getStructuringElement(cv::MORPH_RECT, {3, 3}));
    cv::bitwise_and(value_edges.rowRange(0, mask.rows), near_mask, on_mask);
    edges |= on_mask;
  }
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
}

// How many rows (at 1/scale, of `rows_small`) of the region the locally bright crossbars are
// searched in. With the camera lower than the crossbar every crossbar is above the horizon: down to
// the horizon's lowest point over the region (plus a margin; none when it is above the image).
// Without a pose the field's far edge stands in for the horizon: down to the lowest point of the
// field's top edge over the region. 0 when the search is off.
int CrossbarSearchRows(const FrameContext& ctx, const cv::Rect& roi, int rows_small, const GoalPostOptions& options) {
  const GoalPostCandidateOptions& o = options.candidates;
  const int k = o.scale;
  int rows = 0;
  if (o.crossbar_local_contrast > 0 && !ctx.frame.has_pose && !ctx.field_mask.empty()) {
    int lowest_top = -1;
    for (int u = roi.x; u < roi.x + roi.width; u += 4) {
      int v = 0;
      while (v < ctx.field_mask.rows && ctx.field_mask.at<uint8_t>(v, u) == 0) ++v;
      if (v < ctx.field_mask.rows) lowest_top = std::max(lowest_top, v);
    }
    if (lowest_top >= 0) rows = std::clamp(static_cast<int>(std::ceil((lowest_top + 8.0 - roi.y) / k)), 0, rows_small);
  }
  if (o.crossbar_local_contrast > 0 && ctx.frame.has_pose) {
    const Projection& proj = ctx.projection;
    rows = rows_small;
    const Eigen::Vector3d eye = proj.camera_position_in_ego();
    if (eye.z() < options.goal_height_m) {
      double lowest = -1e9;
      bool seen = false;
      for (int a = 0; a < 72; ++a) {
        const double t = 2 * M_PI * a / 72;
        const auto px = proj.EgoToPixel({eye.x() + 1000.0 * std::cos(t), eye.y() + 1000.0 * std::sin(t), eye.z()});
        if (!px || px->x() < roi.x || px->x() >= roi.x + roi.width) continue;
        seen = true;
        lowest = std::max(lowest, px->y());
      }
      if (seen) rows = std::clamp(static_cast<int>(std::ceil((lowest + 8.0 - roi.y) / k)), 0, rows_small);
    }
  }
  return rows;
}

// The locally bright mask over the first `rows` rows of the region (at 1/scale; `value` is the
// region's V at that scale): brighter by crossbar_local_contrast than the mean of the window
// around, unsaturated and not dark.
cv::Mat LocallyBright(const FrameContext& ctx, const cv::Rect& roi, const cv::Mat& value, int rows, const GoalPostCandidateOptions& o) {
  const int k = o.scale;
  const cv::Size small = value.size();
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
  return local.rowRange(0, rows);
}

}  // namespace

PostCandidates FindPostCandidates(const FrameContext& ctx, const cv::Mat& white_mask, const GoalPostOptions& options) {
  const GoalPostCandidateOptions& o = options.candidates;
  const Projection& proj = ctx.projection;
  const Camera& cam = proj.camera();
  // Posts stand on the field with their tops above it.
  const cv::Rect roi = SearchRegion(ctx, white_mask.size());
  // Hough segments (in pixels) of the white mask and, for crossbars only, of the locally bright
  // mask; both at 1/scale resolution over roi.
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
    HoughInStrips(white, value_edges, roi, o, segments);
    if (const int rows = CrossbarSearchRows(ctx, roi, small.height, options); rows > 0)
      HoughInStrips(LocallyBright(ctx, roi, value, rows, o), value_edges, roi, o, crossbar_segments);
  }
  // Without a pose "up" is the image's up: the vanishing point at infinity above the image.
  const Eigen::Vector3d up = ctx.frame.has_pose ? Eigen::Vector3d(proj.camera_from_ego().linear() * Eigen::Vector3d::UnitZ())
                                                : Eigen::Vector3d(0.0, -1.0, 0.0);
  PostCandidates out;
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
    if (angle <= o.max_vertical_angle_deg) out.vertical.push_back(*n);
    else if (angle >= o.min_horizontal_angle_deg) out.horizontal.push_back(*n);
  }
  for (const cv::Vec4i& s : crossbar_segments)
    if (const auto n = normalized(s); n && AngleToVertical(*n, up) >= o.min_horizontal_angle_deg) out.horizontal.push_back(*n);
  out.vertical = MergeAll(out.vertical, o.merge);
  out.horizontal = MergeAll(out.horizontal, o.merge);
  for (const Segment2& h : out.horizontal) {
    for (const Eigen::Vector2d& e : {h.a, h.b})
      if (const auto p = cam.NormalizedToPixel(e)) out.crossbar_ends_px.push_back(*p);
    const auto a = cam.NormalizedToPixel(h.a), b = cam.NormalizedToPixel(h.b);
    if (a && b) out.crossbars_px.push_back({*a, *b});
  }
  return out;
}

}  // namespace sv::vision::goal_posts
