#include "vision/evaluation/matching.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <tuple>

#include "vision/core/error.h"

namespace sv::vision {

double PolygonMaskIoU(const std::vector<Eigen::Vector2d>& polygon_px, const cv::Mat& mask) {
  SV_REQUIRE(!mask.empty() && mask.type() == CV_8UC1, "the field mask must be a non-empty 8-bit single-channel image");
  cv::Mat truth = mask > 127;
  cv::Mat detected = cv::Mat::zeros(mask.size(), CV_8UC1);
  if (polygon_px.size() >= 3) {
    constexpr int kShift = 8;  // fixed-point fraction bits of the vertices
    constexpr double kScale = 1 << kShift;
    constexpr double kLimit = 1e6;  // keeps far-away vertices inside int range after scaling
    std::vector<cv::Point> pts;
    pts.reserve(polygon_px.size());
    for (const auto& p : polygon_px) {
      const double u = std::clamp(p.x(), -kLimit, kLimit), v = std::clamp(p.y(), -kLimit, kLimit);
      pts.emplace_back(static_cast<int>(std::lround(u * kScale)), static_cast<int>(std::lround(v * kScale)));
    }
    const std::vector<std::vector<cv::Point>> polys{pts};
    cv::fillPoly(detected, polys, cv::Scalar(255), cv::LINE_8, kShift);
  }
  const double inter = cv::countNonZero(truth & detected);
  const double uni = cv::countNonZero(truth | detected);
  return uni > 0 ? inter / uni : 0.0;
}

PointMatching MatchNearest(const std::vector<Eigen::Vector2d>& detections, const std::vector<Eigen::Vector2d>& truths,
                           const std::vector<double>& tolerances) {
  SV_REQUIRE(truths.size() == tolerances.size(), "one tolerance per true instance");
  PointMatching m;
  m.truth_of_detection.assign(detections.size(), -1);
  m.near_any_truth.assign(detections.size(), false);
  std::vector<std::tuple<double, size_t, size_t>> candidates;  // distance, truth, detection
  for (size_t t = 0; t < truths.size(); ++t)
    for (size_t d = 0; d < detections.size(); ++d) {
      const double dist = (detections[d] - truths[t]).norm();
      if (dist <= tolerances[t]) {
        candidates.emplace_back(dist, t, d);
        m.near_any_truth[d] = true;
      }
    }
  std::sort(candidates.begin(), candidates.end());
  std::vector<bool> truth_taken(truths.size(), false);
  for (const auto& [dist, t, d] : candidates) {
    if (truth_taken[t] || m.truth_of_detection[d] >= 0) continue;
    truth_taken[t] = true;
    m.truth_of_detection[d] = static_cast<int>(t);
  }
  return m;
}

double SegmentAngleRad(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c,
                       const Eigen::Vector2d& d) {
  const Eigen::Vector2d u = b - a, v = d - c;
  const double nu = u.norm(), nv = v.norm();
  if (nu < 1e-12 || nv < 1e-12) return M_PI / 2;
  const double cosine = std::min(1.0, std::abs(u.dot(v)) / (nu * nv));
  return std::acos(cosine);
}

double PointSegmentDistance(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (a + t * ab - p).norm();
}

std::optional<Interval> CoveredInterval(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c,
                                        const Eigen::Vector2d& d, double max_distance_m, double max_angle_rad) {
  const double length = (b - a).norm();
  if (length < 1e-12 || (d - c).norm() < 1e-12) return std::nullopt;
  if (!(SegmentAngleRad(a, b, c, d) < max_angle_rad)) return std::nullopt;
  const Eigen::Vector2d u = (b - a) / length;
  const Eigen::Vector2d n(-u.y(), u.x());
  // Along c-d (lambda in [0, 1]) the signed distance to the line a-b and the position along it are
  // both linear in lambda.
  const double s0 = n.dot(c - a), s1 = n.dot(d - a);
  const double t0 = u.dot(c - a), t1 = u.dot(d - a);
  double lo = 0.0, hi = 1.0;
  if (std::abs(s1 - s0) < 1e-15) {
    if (std::abs(s0) > max_distance_m) return std::nullopt;
  } else {
    double la = (-max_distance_m - s0) / (s1 - s0), lb = (max_distance_m - s0) / (s1 - s0);
    if (la > lb) std::swap(la, lb);
    lo = std::max(lo, la);
    hi = std::min(hi, lb);
    if (lo >= hi) return std::nullopt;
  }
  double from = t0 + lo * (t1 - t0), to = t0 + hi * (t1 - t0);
  if (from > to) std::swap(from, to);
  from = std::max(from, 0.0);
  to = std::min(to, length);
  if (!(to > from)) return std::nullopt;
  return Interval{from, to};
}

double UnionLength(std::vector<Interval> intervals) {
  std::sort(intervals.begin(), intervals.end(), [](const Interval& x, const Interval& y) { return x.lo < y.lo; });
  double total = 0.0, cur_lo = 0.0, cur_hi = 0.0;
  bool open = false;
  for (const Interval& i : intervals) {
    if (!(i.hi > i.lo)) continue;
    if (!open || i.lo > cur_hi) {
      if (open) total += cur_hi - cur_lo;
      cur_lo = i.lo;
      cur_hi = i.hi;
      open = true;
    } else {
      cur_hi = std::max(cur_hi, i.hi);
    }
  }
  if (open) total += cur_hi - cur_lo;
  return total;
}

double OnMarkingsShare(const Eigen::Vector2d& c, const Eigen::Vector2d& d, const TrueLineMarkings& markings,
                       double line_max_distance_m, double line_max_angle_rad, double mark_max_distance_m) {
  constexpr double kSpacingM = 0.005;
  constexpr int kMinSamples = 20, kMaxSamples = 4000;
  const double length = (d - c).norm();
  const int n = std::clamp(static_cast<int>(std::ceil(length / kSpacingM)), kMinSamples, kMaxSamples);
  // Straight lines along the detection's direction; the others cannot explain any of its points.
  std::vector<const FieldSegment*> aligned;
  for (const auto& line : markings.straight_lines)
    if (SegmentAngleRad(line.a, line.b, c, d) < line_max_angle_rad) aligned.push_back(&line);
  int on = 0;
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector2d p = c + (d - c) * ((i + 0.5) / n);
    bool hit = false;
    for (const FieldSegment* line : aligned)
      if (PointSegmentDistance(p, line->a, line->b) <= line_max_distance_m) {
        hit = true;
        break;
      }
    if (!hit && markings.circle_center_m)
      hit = std::abs((p - *markings.circle_center_m).norm() - markings.circle_radius_m) <= line_max_distance_m;
    for (size_t k = 0; !hit && k < markings.marks.size(); ++k)
      hit = PointSegmentDistance(p, markings.marks[k].a, markings.marks[k].b) <= mark_max_distance_m;
    if (hit) ++on;
  }
  return static_cast<double>(on) / n;
}

}  // namespace sv::vision
