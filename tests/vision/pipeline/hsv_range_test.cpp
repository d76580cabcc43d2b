// The colour classes' masks: the planar InRange gives cv::inRange's mask (through the 3-channel
// InRange) for ordinary, wrapped, one-value and empty ranges, on every H, S, V combination at
// and around the bounds.
#include "vision/pipeline/hsv_range.h"

#include <gtest/gtest.h>
#include <opencv2/core.hpp>

namespace sv::vision {
namespace {

class PlanarInRangeTest : public ::testing::Test {
 protected:
  PlanarInRangeTest() {
    // Random pixels, then rows that run through every hue and every S, V level.
    cv::RNG rng(7);
    hsv_.create(64, 256, CV_8UC3);
    rng.fill(hsv_, cv::RNG::UNIFORM, cv::Scalar(0, 0, 0), cv::Scalar(180, 256, 256));
    for (int x = 0; x < hsv_.cols; ++x) {
      hsv_.at<cv::Vec3b>(0, x) = cv::Vec3b(static_cast<uchar>(x % 180), 128, 128);
      hsv_.at<cv::Vec3b>(1, x) = cv::Vec3b(60, static_cast<uchar>(x), 128);
      hsv_.at<cv::Vec3b>(2, x) = cv::Vec3b(60, 128, static_cast<uchar>(x));
    }
    cv::split(hsv_, planes_.data());
  }
  void ExpectSame(const HsvRange& r) const {
    cv::Mat expected, actual, diff;
    InRange(hsv_, r, expected);
    InRange(planes_, r, actual);
    ASSERT_EQ(actual.type(), CV_8UC1);
    ASSERT_EQ(actual.size(), hsv_.size());
    cv::compare(expected, actual, diff, cv::CMP_NE);
    EXPECT_EQ(cv::countNonZero(diff), 0) << r.h_min << ".." << r.h_max << " " << r.s_min << ".." << r.s_max << " " << r.v_min
                                         << ".." << r.v_max;
  }
  cv::Mat hsv_;
  std::array<cv::Mat, 3> planes_;
};

TEST_F(PlanarInRangeTest, GivesTheThreeChannelMaskForEveryKindOfRange) {
  ExpectSame({});                        // everything
  ExpectSame({35, 85, 60, 255, 40, 220});  // green
  ExpectSame({0, 179, 0, 60, 170, 255});   // white
  ExpectSame({0, 179, 0, 255, 0, 55});     // black
  ExpectSame({170, 10, 100, 255, 50, 255});  // red, wrapping around 180
  ExpectSame({179, 0, 0, 255, 0, 255});    // the narrowest wrap
  ExpectSame({60, 60, 128, 128, 128, 128});  // one value
  ExpectSame({0, 0, 255, 255, 255, 255});
  ExpectSame({0, 179, 200, 100, 0, 255});  // s_min > s_max: empty (and not a valid range)
  ExpectSame({0, 179, 0, 255, 0, 300});    // v_max beyond 255 (not a valid range)
  // The mask is 255 or 0, and something is in the green range here.
  cv::Mat m;
  InRange(planes_, HsvRange{35, 85, 60, 255, 40, 220}, m);
  EXPECT_GT(cv::countNonZero(m), 0);
  EXPECT_EQ(cv::countNonZero(m) + cv::countNonZero(m == 0), m.rows * m.cols);
  EXPECT_EQ(cv::countNonZero(m == 255), cv::countNonZero(m));
}

}  // namespace
}  // namespace sv::vision
