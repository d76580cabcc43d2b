#include "vision/detectors/circle_evidence.h"

#include <algorithm>
#include <cmath>

#include "vision/core/check_fail.h"

namespace sv::vision {

bool CircleEvidenceOptions::Check(std::string* why) const {
  if (samples < 8 || samples > 720) return CheckFail(why, "samples: must be in [8, 720]");
  if (min_in_view < 1) return CheckFail(why, "min_in_view: must be >= 1");
  if (!(min_on_line >= 0 && min_on_line <= 1)) return CheckFail(why, "min_on_line: must be in [0, 1]");
  if (white_contrast < 0 || white_contrast > 255) return CheckFail(why, "white_contrast: must be in [0, 255]");
  if (search_px < 0 || search_px > 10) return CheckFail(why, "search_px: must be in [0, 10]");
  if (!(grass_offset_m > 0 && grass_offset_m <= 1)) return CheckFail(why, "grass_offset_m: must be in (0, 1]");
  if (!(grass_min_px >= 1 && grass_min_px <= 50)) return CheckFail(why, "grass_min_px: must be in [1, 50]");
  if (!(max_distance_m > 0)) return CheckFail(why, "max_distance_m: must be > 0");
  return true;
}

CircleEvidence CircleEvidenceInImage(const FrameContext& ctx, const Eigen::Vector2d& center_m, double radius_m,
                                     const CircleEvidenceOptions& o) {
  CircleEvidence out;
  const cv::Mat& value = ctx.planes[2];
  if (value.empty() || ctx.field_mask.empty()) return out;
  const cv::Rect image(0, 0, value.cols, value.rows);
  auto pixel_of = [&](const Eigen::Vector2d& g) { return ctx.projection.EgoToPixel({g.x(), g.y(), 0.0}); };
  auto inside = [&](const Eigen::Vector2d& p) { return p.x() >= 0 && p.y() >= 0 && p.x() <= value.cols - 1 && p.y() <= value.rows - 1; };
  // The mean V of the 3x3 pixels around (u, v), clipped to the image (sensor noise averages out).
  auto mean3 = [&](int u, int v) {
    int sum = 0, n = 0;
    for (int y = std::max(0, v - 1); y <= std::min(value.rows - 1, v + 1); ++y) {
      const uint8_t* row = value.ptr<uint8_t>(y);
      for (int x = std::max(0, u - 1); x <= std::min(value.cols - 1, u + 1); ++x) {
        sum += row[x];
        ++n;
      }
    }
    return static_cast<double>(sum) / n;
  };
  auto v_at = [&](const Eigen::Vector2d& p) { return mean3(static_cast<int>(std::lround(p.x())), static_cast<int>(std::lround(p.y()))); };
  for (int k = 0; k < o.samples; ++k) {
    const double a = 2.0 * M_PI * k / o.samples;
    const Eigen::Vector2d dir(std::cos(a), std::sin(a));
    const Eigen::Vector2d g = center_m + radius_m * dir;
    if (g.norm() > o.max_distance_m) continue;
    const auto p = pixel_of(g);
    if (!p || !inside(*p)) continue;
    const int u = static_cast<int>(std::lround(p->x())), v = static_cast<int>(std::lround(p->y()));
    if (ctx.field_mask.at<uint8_t>(v, u) == 0) continue;
    // The grass references: radially in and out on the ground, at least grass_min_px away in the image.
    const auto p_in = pixel_of(center_m + (radius_m - o.grass_offset_m) * dir);
    const auto p_out = pixel_of(center_m + (radius_m + o.grass_offset_m) * dir);
    if (!p_in || !p_out) continue;
    auto away = [&](const Eigen::Vector2d& q) {
      const Eigen::Vector2d d = q - *p;
      const double n = d.norm();
      return n >= o.grass_min_px || n < 1e-9 ? q : Eigen::Vector2d(*p + d * (o.grass_min_px / n));
    };
    const Eigen::Vector2d q_in = away(*p_in), q_out = away(*p_out);
    if (!inside(q_in) || !inside(q_out)) continue;
    ++out.in_view;
    const double grass = 0.5 * (v_at(q_in) + v_at(q_out));
    const cv::Rect window = cv::Rect(u - o.search_px, v - o.search_px, 2 * o.search_px + 1, 2 * o.search_px + 1) & image;
    double brightest = 0;
    for (int y = window.y; y < window.y + window.height; ++y)
      for (int x = window.x; x < window.x + window.width; ++x) brightest = std::max(brightest, mean3(x, y));
    out.on_line += brightest - grass >= o.white_contrast;
  }
  return out;
}

}  // namespace sv::vision
