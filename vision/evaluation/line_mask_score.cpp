#include "vision/evaluation/line_mask_score.h"

#include <cmath>
#include <opencv2/imgproc.hpp>

#include "vision/core/error.h"

namespace sv::vision {

bool LineMaskOptions::Check(std::string* why) const {
  if (!std::isfinite(tolerance_px) || tolerance_px <= 0 || tolerance_px > 50) {
    if (why) *why = "tolerance_px: must be in (0, 50]";
    return false;
  }
  return true;
}

LineMaskScore& LineMaskScore::operator+=(const LineMaskScore& o) {
  segments += o.segments;
  length_px += o.length_px;
  on_mask_length_px += o.on_mask_length_px;
  skeleton_px += o.skeleton_px;
  covered_skeleton_px += o.covered_skeleton_px;
  return *this;
}

cv::Mat Skeleton(const cv::Mat& mask) {
  SV_REQUIRE(mask.type() == CV_8UC1, "Skeleton: expected a CV_8UC1 mask");
  // 0/1 with a one-pixel border of zeros, so every pixel has eight neighbours.
  cv::Mat img = cv::Mat::zeros(mask.rows + 2, mask.cols + 2, CV_8U);
  img(cv::Rect(1, 1, mask.cols, mask.rows)).setTo(1, mask != 0);
  std::vector<cv::Point> remove;
  for (bool changed = true; changed;) {
    changed = false;
    for (int pass = 0; pass < 2; ++pass) {
      remove.clear();
      for (int y = 1; y + 1 < img.rows; ++y) {
        const uchar* up = img.ptr<uchar>(y - 1);
        const uchar* row = img.ptr<uchar>(y);
        const uchar* down = img.ptr<uchar>(y + 1);
        for (int x = 1; x + 1 < img.cols; ++x) {
          if (!row[x]) continue;
          // P2..P9: north, then clockwise.
          const int p[8] = {up[x], up[x + 1], row[x + 1], down[x + 1], down[x], down[x - 1], row[x - 1], up[x - 1]};
          int b = 0, a = 0;
          for (int k = 0; k < 8; ++k) {
            b += p[k];
            a += (p[k] == 0 && p[(k + 1) % 8] == 1);
          }
          if (b < 2 || b > 6 || a != 1) continue;
          const bool ok = pass == 0 ? (p[0] * p[2] * p[4] == 0 && p[2] * p[4] * p[6] == 0)
                                    : (p[0] * p[2] * p[6] == 0 && p[0] * p[4] * p[6] == 0);
          if (ok) remove.emplace_back(x, y);
        }
      }
      for (const cv::Point& q : remove) img.at<uchar>(q) = 0;
      changed = changed || !remove.empty();
    }
  }
  cv::Mat out = img(cv::Rect(1, 1, mask.cols, mask.rows)) * 255;
  return out;
}

namespace {

// Euclidean distance of every pixel to the nearest set pixel of `set` (CV_32F; huge where `set` is
// empty).
cv::Mat DistanceTo(const cv::Mat& set) {
  cv::Mat dist;
  if (cv::countNonZero(set) == 0) {
    dist = cv::Mat(set.size(), CV_32F, cv::Scalar(1e9));
    return dist;
  }
  cv::Mat inverse = set == 0;
  cv::distanceTransform(inverse, dist, cv::DIST_L2, cv::DIST_MASK_PRECISE, CV_32F);
  return dist;
}

}  // namespace

LineMaskScore ScoreLinesAgainstMask(const std::vector<LineDetection>& lines, const cv::Mat& line_mask,
                                    const LineMaskOptions& options) {
  std::string why;
  SV_REQUIRE(options.Check(&why), "ScoreLinesAgainstMask: " + why);
  SV_REQUIRE(line_mask.type() == CV_8UC1 && !line_mask.empty(),
             "ScoreLinesAgainstMask: expected a non-empty CV_8UC1 mask");
  LineMaskScore s;
  const double tol = options.tolerance_px;

  // Precision: samples along each segment, at their nearest pixel.
  const cv::Mat to_mask = DistanceTo(line_mask != 0);
  cv::Mat drawn = cv::Mat::zeros(line_mask.size(), CV_8U);
  for (const LineDetection& l : lines) {
    ++s.segments;
    const Eigen::Vector2d d = l.b_px - l.a_px;
    const double length = d.norm();
    s.length_px += length;
    if (length <= 0) continue;
    const int n = static_cast<int>(std::ceil(length / 0.5)) + 1;
    int on = 0;
    for (int i = 0; i < n; ++i) {
      const Eigen::Vector2d p = l.a_px + d * (static_cast<double>(i) / (n - 1));
      const int x = static_cast<int>(std::lround(p.x())), y = static_cast<int>(std::lround(p.y()));
      if (x < 0 || y < 0 || x >= line_mask.cols || y >= line_mask.rows) continue;
      on += to_mask.at<float>(y, x) <= tol;
    }
    s.on_mask_length_px += length * on / n;
    cv::line(drawn, cv::Point(static_cast<int>(std::lround(l.a_px.x())), static_cast<int>(std::lround(l.a_px.y()))),
             cv::Point(static_cast<int>(std::lround(l.b_px.x())), static_cast<int>(std::lround(l.b_px.y()))),
             cv::Scalar(255), 1, cv::LINE_8);
  }

  // Recall: the mask's skeleton pixels near a drawn segment.
  const cv::Mat skeleton = Skeleton(line_mask);
  s.skeleton_px = cv::countNonZero(skeleton);
  if (s.skeleton_px > 0 && !lines.empty()) {
    const cv::Mat near = DistanceTo(drawn) <= tol;
    cv::Mat covered;
    cv::bitwise_and(skeleton, near, covered);
    s.covered_skeleton_px = cv::countNonZero(covered);
  }
  return s;
}

}  // namespace sv::vision
