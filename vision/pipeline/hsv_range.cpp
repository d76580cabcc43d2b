#include "vision/pipeline/hsv_range.h"

#include <opencv2/core.hpp>

namespace sv::vision {

bool HsvRange::Check(std::string* why) const {
  auto fail = [&](const char* m) { if (why) *why = m; return false; };
  if (h_min < 0 || h_min > 179 || h_max < 0 || h_max > 179) return fail("h_min/h_max: must be in [0, 179]");
  if (s_min < 0 || s_max > 255 || s_min > s_max) return fail("s_min/s_max: must satisfy 0 <= s_min <= s_max <= 255");
  if (v_min < 0 || v_max > 255 || v_min > v_max) return fail("v_min/v_max: must satisfy 0 <= v_min <= v_max <= 255");
  return true;
}

void InRange(const cv::Mat& hsv, const HsvRange& r, cv::Mat& mask) {
  if (r.h_min <= r.h_max) {
    cv::inRange(hsv, cv::Scalar(r.h_min, r.s_min, r.v_min), cv::Scalar(r.h_max, r.s_max, r.v_max), mask);
    return;
  }
  cv::Mat upper;
  cv::inRange(hsv, cv::Scalar(r.h_min, r.s_min, r.v_min), cv::Scalar(179, r.s_max, r.v_max), mask);
  cv::inRange(hsv, cv::Scalar(0, r.s_min, r.v_min), cv::Scalar(r.h_max, r.s_max, r.v_max), upper);
  mask |= upper;
}

}  // namespace sv::vision
