#include "vision/detectors/field_line_detector.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include <opencv2/imgproc.hpp>
#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "vision/core/check_fail.h"
#include "vision/detectors/option_range_check.h"
#include "vision/detectors/paper_probabilities.h"
#include "vision/detectors/probabilistic_hough.h"

namespace sv::vision {

bool FieldLineOptions::Check(std::string* why) const {
  OptionRangeCheck range;
  VisitFieldLineOptions(*this, range);
  if (!range.ok()) return CheckFail(why, range.why());
  if (blur_px > 1 && blur_px % 2 == 0) return CheckFail(why, "blur_px: must be 0, 1 or odd up to 9");
  if (!(canny_low <= canny_high)) return CheckFail(why, "canny_low: must be <= canny_high");
  if (min_v_w > check_points) return CheckFail(why, "min_v_w: must be <= check_points");
  if (min_v_g > 2 * check_points) return CheckFail(why, "min_v_g: must be <= 2 * check_points");
  if (min_v_e > 2 * check_points) return CheckFail(why, "min_v_e: must be <= 2 * check_points");
  std::string w;
  if (!merge.Check(&w)) return CheckFail(why, "merge." + w);
  return true;
}

std::vector<LineDetection> FieldLineResult::Reported(const FieldLineOptions& options) const {
  std::vector<LineDetection> out;
  for (const LineDetection& l : lines)
    if (image_space ? (l.b_px - l.a_px).norm() >= options.image_min_report_length_px : l.length_m() >= options.min_report_length_m)
      out.push_back(l);
  return out;
}

double MedianFieldGradient(const cv::Mat& channel, const cv::Mat& field_mask, const cv::Rect& roi) {
  // Sampled on every second row and column, each sample with its full 3x3 neighbourhood: a quarter
  // of the field's pixels, whose median is the full one's within about a bin, in a quarter of the
  // time (two float Sobel passes and a masked histogram per channel took a third of the stage).
  // Per row in three passes: the squared gradients of the sampled columns, their bins (square
  // roots four at a time where SSE2 is there: a scalar std::sqrt is a branch for errno the compiler
  // keeps), then the histogram of those inside the field. The same bins as one pass per pixel.
  constexpr int kStep = 2, kBins = 512;
  constexpr float kBinWidth = 2.0f;
  std::array<int, kBins> hist{};
  int count = 0;
  const cv::Rect inner = roi & cv::Rect(1, 1, channel.cols - 2, channel.rows - 2);
  if (inner.empty()) return 0.0;
  const int samples = (inner.width + kStep - 1) / kStep;
  std::vector<int> squared(static_cast<size_t>(samples)), bins(static_cast<size_t>(samples));
  for (int v = inner.y; v < inner.y + inner.height; v += kStep) {
    const uint8_t* up = channel.ptr<uint8_t>(v - 1) + inner.x;
    const uint8_t* mid = channel.ptr<uint8_t>(v) + inner.x;
    const uint8_t* down = channel.ptr<uint8_t>(v + 1) + inner.x;
    const uint8_t* mask = field_mask.ptr<uint8_t>(v) + inner.x;
    int* g2 = squared.data();
    int* bin = bins.data();
    for (int j = 0, k = 0; j < samples; ++j, k += kStep) {
      const int gx = (up[k + 1] - up[k - 1]) + 2 * (mid[k + 1] - mid[k - 1]) + (down[k + 1] - down[k - 1]);
      const int gy = (down[k - 1] + 2 * down[k] + down[k + 1]) - (up[k - 1] + 2 * up[k] + up[k + 1]);
      g2[j] = gx * gx + gy * gy;
    }
    int j = 0;
#if defined(__SSE2__)
    for (; j + 4 <= samples; j += 4) {
      const __m128 root = _mm_sqrt_ps(_mm_cvtepi32_ps(_mm_loadu_si128(reinterpret_cast<const __m128i*>(g2 + j))));
      _mm_storeu_si128(reinterpret_cast<__m128i*>(bin + j), _mm_cvttps_epi32(_mm_div_ps(root, _mm_set1_ps(kBinWidth))));
    }
#endif
    for (; j < samples; ++j) bin[j] = static_cast<int>(std::sqrt(static_cast<float>(g2[j])) / kBinWidth);
    for (int i = 0; i < samples; ++i) {
      if (mask[i * kStep] == 0 || bin[i] >= kBins) continue;  // outside the field; beyond the histogram's range
      ++hist[static_cast<size_t>(bin[i])];
      ++count;
    }
  }
  if (count == 0) return 0.0;
  int seen = 0, bin = 0;
  for (; bin < kBins - 1 && 2 * (seen + hist[static_cast<size_t>(bin)]) < count; ++bin) seen += hist[static_cast<size_t>(bin)];
  return (bin + 0.5) * kBinWidth;
}

cv::Mat LineChannel(const FrameContext& ctx, const FieldLineOptions& o, const cv::Rect& roi) {
  if (o.saturation_weight <= 0 || ctx.field_mask.empty()) return ctx.planes[2];
  // S's weight is scaled so that its texture over the field adds no more than V's own: real grass
  // is often far noisier in S than in V (and S's noise grows as 1 / V in dim light).
  const double g_v = MedianFieldGradient(ctx.planes[2], ctx.field_mask, roi);
  const double g_s = MedianFieldGradient(ctx.planes[1], ctx.field_mask, roi);
  const double ratio = std::min(1.0, std::max(g_v, 1.0) / std::max(g_s, 1.0));
  const double weight = o.saturation_weight * ratio;
  cv::Mat w = ctx.planes[2].clone();  // the context's V plane is shared: never write into it
  const double s_grass = ctx.grass_median_s >= 0 ? ctx.grass_median_s : 128.0;
  cv::addWeighted(ctx.planes[2](roi), 1.0, ctx.planes[1](roi), -weight, weight * s_grass, w(roi), CV_8U);
  return w;
}

namespace {

bool InImage(const cv::Mat& m, int u, int v) { return u >= 0 && v >= 0 && u < m.cols && v < m.rows; }

}  // namespace

bool CheckLineSegment(const FrameContext& ctx, const cv::Mat& value, const cv::Mat& edges, const FieldLineOptions& o,
                      const Eigen::Vector2d& a_px, const Eigen::Vector2d& b_px, LineCandidate& out) {
  const Projection& proj = ctx.projection;
  const bool posed = ctx.frame.has_pose;
  out.a_px = a_px;
  out.b_px = b_px;
  out.v_w = out.v_g = out.v_e = 0;
  Eigen::Vector2d n(0, 0);  // posed: the ground normal of the line
  if (posed) {
    const auto ga = proj.PixelToGround(a_px, o.max_distance_m + 2.0);
    const auto gb = proj.PixelToGround(b_px, o.max_distance_m + 2.0);
    if (!ga || !gb) return false;
    if (ga->norm() > o.max_distance_m || gb->norm() > o.max_distance_m) return false;
    out.ground = {*ga, *gb};
    if (out.ground.Length() < 1e-6) return false;
    const Eigen::Vector2d u = out.ground.Direction();
    n = {-u.y(), u.x()};
  } else {
    out.ground = {};
  }
  // The normals run across the line in the image (perpendicular to the segment there) and are
  // normal_half_length_m long across the line on the ground: a ground-plane perpendicular itself
  // would, for an oblique far line, map almost along the line in the image.
  const Eigen::Vector2d d_img = b_px - a_px;
  if (d_img.norm() < 1e-9) return false;
  const Eigen::Vector2d n_img = Eigen::Vector2d(-d_img.y(), d_img.x()).normalized();
  const int rows = value.rows;
  std::vector<int> vs;
  std::vector<cv::Point> pts;
  for (int i = 0; i < o.check_points; ++i) {
    // Points at the centres of check_points equal parts of the segment, in the image.
    const double t = (i + 0.5) / o.check_points;
    const Eigen::Vector2d p_px = a_px + t * d_img;
    double half_px = 0;
    if (posed) {
      const auto p_g = proj.PixelToGround(p_px, o.max_distance_m + 2.0);
      const auto q_g = proj.PixelToGround(p_px + n_img, o.max_distance_m + 3.0);
      if (!p_g || !q_g) continue;
      const double m_per_px = std::abs((*q_g - *p_g).dot(n));
      if (m_per_px < 1e-6) continue;
      half_px = std::clamp(o.normal_half_length_m / m_per_px, o.min_normal_px, 40.0);
    } else {
      const double row = std::clamp(p_px.y() / std::max(1, rows - 1), 0.0, 1.0);
      half_px = std::max(o.min_normal_px, o.min_normal_px + (o.image_normal_half_px - o.min_normal_px) * row);
      // A wide line (near the camera) covers a short normal: reach past its white run, up to 4x.
      for (int grow = 0; grow < 2; ++grow) {
        const auto on_white = [&](const Eigen::Vector2d& q) {
          const int qu = cvRound(q.x()), qv = cvRound(q.y());
          return InImage(value, qu, qv) && ctx.green_mask.at<uint8_t>(qv, qu) == 0;
        };
        if (!on_white(p_px - half_px * n_img) && !on_white(p_px + half_px * n_img)) break;
        half_px *= 2;
      }
    }
    const Eigen::Vector2d e_minus = p_px - half_px * n_img, d = 2.0 * half_px * n_img;
    // Pixels along the normal from its - end to its + end.
    const int steps = std::max(2, static_cast<int>(std::ceil(std::max(std::abs(d.x()), std::abs(d.y())))));
    pts.clear();
    vs.clear();
    for (int k = 0; k <= steps; ++k) {
      const Eigen::Vector2d q = e_minus + d * (static_cast<double>(k) / steps);
      const int qu = cvRound(q.x()), qv = cvRound(q.y());
      if (!InImage(value, qu, qv)) continue;
      pts.emplace_back(qu, qv);
      vs.push_back(value.at<uint8_t>(qv, qu));
    }
    if (pts.size() < 3) continue;
    const size_t bright = static_cast<size_t>(std::max_element(vs.begin(), vs.end()) - vs.begin());
    const int ends = std::max(vs.front(), vs.back());
    const cv::Point b = pts[bright];
    // White: brighter than the normal's ends (and, with white_saturation_drop, less saturated than
    // both: a bright grass blade is still green), or in the user's white class.
    const cv::Mat& sat = ctx.planes[1];
    const bool paler = o.white_saturation_drop <= 0 ||
                       sat.at<uint8_t>(b) + o.white_saturation_drop <= std::min(sat.at<uint8_t>(pts.front()), sat.at<uint8_t>(pts.back()));
    if ((vs[bright] - ends >= o.white_contrast && paler) || ctx.white_mask.at<uint8_t>(b) != 0) ++out.v_w;
    out.v_g += (ctx.green_mask.at<uint8_t>(pts.front()) != 0) + (ctx.green_mask.at<uint8_t>(pts.back()) != 0);
    // An ideal painted line gives a pair of edges, one on each side of its brightest pixel.
    bool edge_minus = false, edge_plus = false;
    for (size_t k = 0; k < pts.size(); ++k) {
      if (edges.at<uint8_t>(pts[k]) == 0) continue;
      if (k <= bright) edge_minus = true;
      if (k >= bright) edge_plus = true;
    }
    out.v_e += edge_minus + edge_plus;
  }
  return out.v_w >= o.min_v_w && out.v_g >= o.min_v_g && out.v_e >= o.min_v_e;
}

FieldLineResult DetectFieldLines(const FrameContext& ctx, const FieldLineOptions& options, cv::Mat* field_edges_out) {
  const FieldLineOptions& o = options;
  FieldLineResult out;
  out.image_space = !ctx.frame.has_pose;
  if (field_edges_out) field_edges_out->release();
  if (ctx.field_mask.empty()) return out;
  // Work inside the field boundary's bounding box only (plus the blur's and Canny's reach).
  const cv::Rect image(0, 0, ctx.field_mask.cols, ctx.field_mask.rows);
  const cv::Rect roi = ctx.field_polygon.empty() ? image : cv::boundingRect(ctx.field_polygon) & image;
  if (roi.area() == 0) return out;
  // The channel the checks and Canny read (V, or W with saturation_weight): blurred inside the
  // box (the context's V plane is shared: never blur it in place), unblurred elsewhere.
  const cv::Mat channel = LineChannel(ctx, o, roi);
  out.channel = channel;
  cv::Mat value = channel;
  if (o.blur_px > 1) {
    value = channel.clone();
    cv::GaussianBlur(channel(roi), value(roi), cv::Size(o.blur_px, o.blur_px), 0);
  }
  const cv::Mat v = value(roi);
  cv::Mat edges = cv::Mat::zeros(ctx.field_mask.size(), CV_8U);
  cv::Canny(v, edges(roi), o.canny_low, o.canny_high, 3, true);
  // The field, eroded into field_edges itself (never into the context's field mask, which the
  // stages after this one read), then the edges inside it.
  cv::Mat field_edges;
  if (o.field_erode_px > 0) {
    cv::erode(ctx.field_mask(roi), field_edges,
              cv::getStructuringElement(cv::MORPH_RECT, {2 * o.field_erode_px + 1, 2 * o.field_erode_px + 1}));
    cv::bitwise_and(edges(roi), field_edges, field_edges);
  } else {
    cv::bitwise_and(edges(roi), ctx.field_mask(roi), field_edges);
  }
  if (field_edges_out) {
    *field_edges_out = cv::Mat::zeros(ctx.field_mask.size(), CV_8U);
    field_edges.copyTo((*field_edges_out)(roi));
  }
  std::vector<cv::Vec4i> segments;
  ProbabilisticHough(field_edges, segments, o.hough_rho_px, o.hough_theta_deg * M_PI / 180.0, o.hough_threshold,
                  o.hough_min_length_px, o.hough_max_gap_px);
  for (cv::Vec4i& s : segments) s += cv::Vec4i(roi.x, roi.y, roi.x, roi.y);
  out.hough_segments = static_cast<int>(segments.size());

  // Posed: the accepted segments merge on the ground (metres); without a pose in the image (px).
  std::vector<Segment2> to_merge;
  for (const cv::Vec4i& s : segments) {
    LineCandidate c;
    if (!CheckLineSegment(ctx, value, edges, o, {s[0], s[1]}, {s[2], s[3]}, c)) continue;
    to_merge.push_back(out.image_space ? Segment2{c.a_px, c.b_px} : c.ground);
    out.accepted.push_back(c);
  }
  MergeOptions merge = o.merge;
  if (out.image_space) merge.max_distance = o.image_merge_distance_px;
  std::vector<std::vector<int>> sources;
  const std::vector<Segment2> merged = MergeAll(to_merge, merge, &sources);
  const double vgm = 2.0 * o.check_points, vem = 2.0 * o.check_points;
  for (size_t i = 0; i < merged.size(); ++i) {
    LineDetection l;
    l.a_m = merged[i].a;
    l.b_m = merged[i].b;
    // The merged line's counts: the length-weighted mean of the segments merged into it.
    double w = 0, vw = 0, vg = 0, ve = 0;
    for (int k : sources[i]) {
      const LineCandidate& c = out.accepted[static_cast<size_t>(k)];
      const double len = to_merge[static_cast<size_t>(k)].Length();
      w += len;
      vw += len * c.v_w;
      vg += len * c.v_g;
      ve += len * c.v_e;
    }
    if (w > 0) {
      l.v_w = static_cast<int>(std::lround(vw / w));
      l.v_g = static_cast<int>(std::lround(vg / w));
      l.v_e = static_cast<int>(std::lround(ve / w));
    }
    if (out.image_space) {
      // No length in metres: eq. (1)'s check terms alone.
      l.a_px = merged[i].a;
      l.b_px = merged[i].b;
      l.a_m = l.b_m = {0, 0};
      l.probability = std::clamp(vg / std::max(w, 1e-12) / vgm, 0.0, 1.0) * std::clamp(ve / std::max(w, 1e-12) / vem, 0.0, 1.0);
      out.lines.push_back(l);
      continue;
    }
    l.probability = LineProbability(merged[i].Length(), vg / std::max(w, 1e-12), ve / std::max(w, 1e-12), vgm, vem);
    const auto pa = ctx.projection.EgoToPixel({l.a_m.x(), l.a_m.y(), 0.0});
    const auto pb = ctx.projection.EgoToPixel({l.b_m.x(), l.b_m.y(), 0.0});
    l.a_px = pa.value_or(Eigen::Vector2d(-1, -1));
    l.b_px = pb.value_or(Eigen::Vector2d(-1, -1));
    out.lines.push_back(l);
  }
  return out;
}

}  // namespace sv::vision
