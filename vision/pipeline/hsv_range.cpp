#include "vision/pipeline/hsv_range.h"

#include <cstdint>

#include <opencv2/core.hpp>

#include "vision/core/check_fail.h"

namespace sv::vision {

bool HsvRange::Check(std::string* why) const {
  if (h_min < 0 || h_min > 179 || h_max < 0 || h_max > 179) return CheckFail(why, "h_min/h_max: must be in [0, 179]");
  if (s_min < 0 || s_max > 255 || s_min > s_max) return CheckFail(why, "s_min/s_max: must satisfy 0 <= s_min <= s_max <= 255");
  if (v_min < 0 || v_max > 255 || v_min > v_max) return CheckFail(why, "v_min/v_max: must satisfy 0 <= v_min <= v_max <= 255");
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

void InRange(const std::array<cv::Mat, 3>& planes, const HsvRange& r, cv::Mat& mask) {
  const cv::Mat& h = planes[0];
  const cv::Mat& s = planes[1];
  const cv::Mat& v = planes[2];
  CV_Assert(h.type() == CV_8UC1 && s.type() == CV_8UC1 && v.type() == CV_8UC1 && h.size() == s.size() && h.size() == v.size());
  if (!r.Check()) {  // bounds outside H, S, V's ranges: as the 3-channel version reads them
    cv::Mat hsv;
    cv::merge(planes.data(), 3, hsv);
    InRange(hsv, r, mask);
    return;
  }
  mask.create(h.size(), CV_8UC1);
  // x in [lo, hi] as one unsigned compare, (x - lo) mod 256 <= hi - lo, and the mask byte as the
  // negated AND of the tests: a form the compiler turns into 16-byte vector code.
  const bool wraps = r.h_min > r.h_max;  // then [h_min, 179] or [0, h_max]
  const auto h0 = static_cast<uint8_t>(wraps ? 0 : r.h_min), hw = static_cast<uint8_t>(r.h_max - (wraps ? 0 : r.h_min));
  const auto h2 = static_cast<uint8_t>(r.h_min), h2w = static_cast<uint8_t>(179 - r.h_min);  // the wrap's upper half
  const auto s0 = static_cast<uint8_t>(r.s_min), sw = static_cast<uint8_t>(r.s_max - r.s_min);
  const auto v0 = static_cast<uint8_t>(r.v_min), vw = static_cast<uint8_t>(r.v_max - r.v_min);
  const int n = h.cols;
  for (int y = 0; y < h.rows; ++y) {
    const uint8_t* __restrict hp = h.ptr<uint8_t>(y);
    const uint8_t* __restrict sp = s.ptr<uint8_t>(y);
    const uint8_t* __restrict vp = v.ptr<uint8_t>(y);
    uint8_t* __restrict out = mask.ptr<uint8_t>(y);
    for (int x = 0; x < n; ++x) {
      uint8_t hue = static_cast<uint8_t>(hp[x] - h0) <= hw;
      if (wraps) hue |= static_cast<uint8_t>(static_cast<uint8_t>(hp[x] - h2) <= h2w);
      const uint8_t in = hue & (static_cast<uint8_t>(sp[x] - s0) <= sw) & (static_cast<uint8_t>(vp[x] - v0) <= vw);
      out[x] = static_cast<uint8_t>(-in);
    }
  }
}

}  // namespace sv::vision
