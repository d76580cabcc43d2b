// The paper's augmentation (ball_augmentation.h): ten versions, the rotations by +-10 and +-20
// degrees counter-clockwise as shown, each with and without mirroring, nothing larger.
#include "calibration/ball/ball_augmentation.h"

#include <cmath>
#include <set>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

namespace sv::calibration {
namespace {

// The centroid of the bright pixels.
cv::Point2d Bright(const cv::Mat& grey) {
  const cv::Moments m = cv::moments(grey > 128, true);
  return {m.m10 / m.m00, m.m01 / m.m00};
}

TEST(BallAugmentationTest, TenVersionsTheOriginalFirstEachWithAndWithoutMirroring) {
  cv::Mat crop(41, 41, CV_8UC3, cv::Scalar(40, 120, 40));
  cv::circle(crop, {20, 20}, 12, cv::Scalar(230, 230, 230), -1);
  const auto versions = AugmentBall(crop);
  ASSERT_EQ(static_cast<int>(versions.size()), kAugmentedCount);
  EXPECT_EQ(cv::norm(versions[0].crop, crop, cv::NORM_INF), 0.0);
  EXPECT_EQ(versions[0].transform, "original");
  std::set<std::string> names;
  std::multiset<double> angles;
  int mirrored = 0;
  for (const AugmentedCrop& v : versions) {
    EXPECT_EQ(v.crop.size(), crop.size());
    EXPECT_EQ(v.crop.type(), crop.type());
    names.insert(v.transform);
    angles.insert(v.angle_deg);
    mirrored += v.mirrored;
    EXPECT_LE(std::abs(v.angle_deg), 20.0) << "no rotation larger than the paper's 20 degrees";
  }
  EXPECT_EQ(names.size(), 10u);
  EXPECT_EQ(mirrored, 5);
  EXPECT_EQ(angles, (std::multiset<double>{0, 0, 10, 10, -10, -10, 20, 20, -20, -20}));
  cv::Mat flipped;
  cv::flip(crop, flipped, 1);
  EXPECT_EQ(versions[1].transform, "mirror");
  EXPECT_EQ(cv::norm(versions[1].crop, flipped, cv::NORM_INF), 0.0);
}

TEST(BallAugmentationTest, AMarkTurnsByTheAngleAboutTheCentreAndMirroringFlipsItLeftRight) {
  // A dot 15 px right of the centre of a 61 px crop.
  cv::Mat crop(61, 61, CV_8UC1, cv::Scalar(0));
  cv::circle(crop, {30 + 15, 30}, 2, cv::Scalar(255), -1);
  for (const AugmentedCrop& v : AugmentBall(crop)) {
    const double a = v.angle_deg * M_PI / 180;
    // Counter-clockwise as shown (y down): the dot rises for a positive angle.
    double x = 15 * std::cos(a), y = -15 * std::sin(a);
    if (v.mirrored) x = -x;
    const cv::Point2d p = Bright(v.crop);
    EXPECT_NEAR(p.x, 30 + x, 0.35) << v.transform;
    EXPECT_NEAR(p.y, 30 + y, 0.35) << v.transform;
  }
}

}  // namespace
}  // namespace sv::calibration
