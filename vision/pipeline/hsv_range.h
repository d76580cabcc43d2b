#pragma once
// A colour class as a box in OpenCV's 8-bit HSV space (H in [0, 180), S and V in [0, 255]),
// the user's tuning unit (paper: "a user-selected green color range"). A hue range with
// h_min > h_max wraps around 180 (for reds).
#include <array>
#include <string>

#include <opencv2/core/mat.hpp>

namespace sv::vision {

struct HsvRange {
  int h_min = 0, h_max = 179;   // [0, 179]
  int s_min = 0, s_max = 255;   // [0, 255]
  int v_min = 0, v_max = 255;   // [0, 255]
  bool Check(std::string* why = nullptr) const;
  bool Contains(const cv::Vec3b& hsv) const {
    const int h = hsv[0], s = hsv[1], v = hsv[2];
    const bool hue = h_min <= h_max ? (h >= h_min && h <= h_max) : (h >= h_min || h <= h_max);
    return hue && s >= s_min && s <= s_max && v >= v_min && v <= v_max;
  }
};

// 255 where the HSV image lies in the range, else 0 (CV_8U).
void InRange(const cv::Mat& hsv, const HsvRange& range, cv::Mat& mask);

// The same from the H, S and V planes (CV_8U each, one size): one pass that the compiler
// vectorises, about a tenth of cv::inRange's instructions on the 3-channel image (which the
// pipeline splits into planes anyway); the result is the same mask.
void InRange(const std::array<cv::Mat, 3>& hsv_planes, const HsvRange& range, cv::Mat& mask);

}  // namespace sv::vision
