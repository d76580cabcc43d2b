#include "vision/detectors/body_mask.h"

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include "vision/geometry/kinematics.h"

namespace sv::vision {
namespace {

Projection Looking(double head_pitch, double head_yaw = 0.0) {
  KinematicState s;
  s.head_pitch_rad = head_pitch;
  s.head_yaw_rad = head_yaw;
  return Projection(Camera(DefaultWideAngleCamera()), EgoFromCamera(RobotDescription{}, s));
}

TEST(BodyMaskTest, LookingAheadShowsNoOwnBody) {
  const cv::Mat mask = BodyMask(Looking(0.0), BodyMaskOptions{});
  EXPECT_EQ(cv::countNonZero(mask), 0);
}

TEST(BodyMaskTest, LookingDownMasksWhereTheOwnFeetAppear) {
  const Projection proj = Looking(1.0);
  BodyMaskOptions o;
  o.dilate_px = 0;
  const cv::Mat mask = BodyMask(proj, o);
  EXPECT_GT(cv::countNonZero(mask), 1000);
  // The own feet (inside the box) project into the mask; a point 1 m ahead does not.
  for (const Eigen::Vector3d& p : {Eigen::Vector3d(0.1, 0.1, 0.02), Eigen::Vector3d(0.1, -0.1, 0.02), Eigen::Vector3d(0.15, 0.0, 0.0)}) {
    const auto px = proj.EgoToPixel(p);
    ASSERT_TRUE(px.has_value());
    if (!proj.camera().model().InImage(*px)) continue;
    EXPECT_NE(mask.at<uint8_t>(cvRound(px->y()), cvRound(px->x())), 0) << p.transpose();
  }
  const auto ahead = proj.EgoToPixel({1.0, 0.0, 0.0});
  ASSERT_TRUE(ahead.has_value());
  EXPECT_EQ(mask.at<uint8_t>(cvRound(ahead->y()), cvRound(ahead->x())), 0);
}

TEST(BodyMaskTest, TheMaskFollowsTheHeadAngles) {
  BodyMaskOptions o;
  o.dilate_px = 0;
  const int steep = cv::countNonZero(BodyMask(Looking(1.1), o));
  const int mild = cv::countNonZero(BodyMask(Looking(0.7), o));
  EXPECT_GT(steep, mild);
  // Turning the head left moves the body to the right of the image.
  const cv::Mat left = BodyMask(Looking(1.0, 0.6), o);
  const cv::Moments m = cv::moments(left, true);
  ASSERT_GT(m.m00, 0);
  EXPECT_GT(m.m10 / m.m00, 320.0);
}

}  // namespace
}  // namespace sv::vision
