#include "vision/learning/colour_histograms.h"

#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>

#include "vision/core/error.h"

namespace sv::vision {
namespace {

void Normalise(std::vector<float>& h) {
  double s = 0;
  for (float x : h) s += x;
  if (s > 0)
    for (float& x : h) x = static_cast<float>(x / s);
}

}  // namespace

bool HistogramBins::Check(std::string* why) const {
  for (const auto& [name, n] : {std::pair{"h", h}, std::pair{"s", s}, std::pair{"v", v}})
    if (n < 2 || n > 256) {
      if (why) *why = std::string(name) + "_bins: must be in [2, 256]";
      return false;
    }
  if (grey_s < 0 || grey_s > 255) {
    if (why) *why = "grey_s: must be in [0, 255]";
    return false;
  }
  return true;
}

HsvHistograms DiscHistograms(const std::array<cv::Mat, 3>& planes, const Eigen::Vector2d& c, double r, const HistogramBins& bins) {
  SV_REQUIRE(planes[0].type() == CV_8U && planes[1].type() == CV_8U && planes[2].type() == CV_8U, "DiscHistograms: expected 8-bit planes");
  HsvHistograms out;
  out.h.assign(static_cast<size_t>(bins.hue_length()), 0.f);
  out.s.assign(static_cast<size_t>(bins.s), 0.f);
  out.v.assign(static_cast<size_t>(bins.v), 0.f);
  const int rows = planes[0].rows, cols = planes[0].cols;
  const int y0 = std::max(0, static_cast<int>(std::floor(c.y() - r))), y1 = std::min(rows - 1, static_cast<int>(std::ceil(c.y() + r)));
  const double r2 = r * r;
  for (int y = y0; y <= y1; ++y) {
    const double dy = y - c.y();
    if (dy * dy > r2) continue;
    const double dx = std::sqrt(r2 - dy * dy);
    const int x0 = std::max(0, static_cast<int>(std::ceil(c.x() - dx))), x1 = std::min(cols - 1, static_cast<int>(std::floor(c.x() + dx)));
    const uint8_t* ph = planes[0].ptr<uint8_t>(y);
    const uint8_t* ps = planes[1].ptr<uint8_t>(y);
    const uint8_t* pv = planes[2].ptr<uint8_t>(y);
    for (int x = x0; x <= x1; ++x) {
      const int hue_bin = ps[x] < bins.grey_s ? bins.h : std::min(bins.h - 1, ph[x] * bins.h / 180);
      out.h[static_cast<size_t>(hue_bin)] += 1.f;
      out.s[static_cast<size_t>(ps[x] * bins.s / 256)] += 1.f;
      out.v[static_cast<size_t>(pv[x] * bins.v / 256)] += 1.f;
    }
  }
  Normalise(out.h);
  Normalise(out.s);
  Normalise(out.v);
  return out;
}

HsvHistograms CropHistograms(const cv::Mat& bgr_crop, double crop_context, double disc_fraction, const HistogramBins& bins) {
  SV_REQUIRE(bgr_crop.type() == CV_8UC3 && !bgr_crop.empty(), "CropHistograms: expected a BGR crop");
  cv::Mat hsv;
  cv::cvtColor(bgr_crop, hsv, cv::COLOR_BGR2HSV);
  std::array<cv::Mat, 3> planes;
  cv::split(hsv, planes);
  const double side = std::min(bgr_crop.cols, bgr_crop.rows);
  const Eigen::Vector2d center((bgr_crop.cols - 1) / 2.0, (bgr_crop.rows - 1) / 2.0);
  return DiscHistograms(planes, center, disc_fraction * side / (2.0 * crop_context), bins);
}

double BhattacharyyaDistance(const std::vector<float>& a, const std::vector<float>& b) {
  SV_REQUIRE(a.size() == b.size(), "BhattacharyyaDistance: histograms of different lengths");
  double sa = 0, sb = 0, cross = 0;
  for (size_t i = 0; i < a.size(); ++i) {
    sa += a[i];
    sb += b[i];
    cross += std::sqrt(static_cast<double>(a[i]) * b[i]);
  }
  if (sa <= 0 || sb <= 0) return 1.0;
  return std::sqrt(std::max(0.0, 1.0 - cross / std::sqrt(sa * sb)));
}

double ColourDistance(const HsvHistograms& a, const HsvHistograms& b) {
  return (BhattacharyyaDistance(a.h, b.h) + BhattacharyyaDistance(a.s, b.s) + BhattacharyyaDistance(a.v, b.v)) / 3.0;
}

double BallColourModel::Distance(const HsvHistograms& h) const {
  double best = 1.0;
  for (const HsvHistograms& p : prototypes) best = std::min(best, ColourDistance(h, p));
  return best;
}

}  // namespace sv::vision
