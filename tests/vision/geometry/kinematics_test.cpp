#include "vision/geometry/kinematics.h"

#include <random>

#include <gtest/gtest.h>

namespace sv::vision {
namespace {

TEST(KinematicsTest, RollPitchYawIsRzRyRx) {
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> a(-1.5, 1.5);
  for (int i = 0; i < 50; ++i) {
    const double r = a(rng), p = a(rng), y = a(rng);
    const Eigen::Matrix3d expected = (Eigen::AngleAxisd(y, Eigen::Vector3d::UnitZ()) *
                                      Eigen::AngleAxisd(p, Eigen::Vector3d::UnitY()) *
                                      Eigen::AngleAxisd(r, Eigen::Vector3d::UnitX())).toRotationMatrix();
    EXPECT_LT((RotationFromRollPitchYaw(r, p, y) - expected).norm(), 1e-12);
  }
}

TEST(KinematicsTest, DefaultRobotCameraIsAboutEightyCentimetresUpLookingForward) {
  const RobotDescription robot;
  const Eigen::Isometry3d t = EgoFromCamera(robot, KinematicState{});
  EXPECT_NEAR(t.translation().z(), 0.81, 0.02);
  EXPECT_NEAR(t.translation().x(), 0.05, 1e-9);
  // Optical axis (camera z) along ego x; image right (camera x) along ego -y; image down along -z.
  EXPECT_LT((t.linear().col(2) - Eigen::Vector3d::UnitX()).norm(), 1e-12);
  EXPECT_LT((t.linear().col(0) + Eigen::Vector3d::UnitY()).norm(), 1e-12);
  EXPECT_LT((t.linear().col(1) + Eigen::Vector3d::UnitZ()).norm(), 1e-12);
}

TEST(KinematicsTest, PositivePitchLooksDownAndPositiveYawLooksLeft) {
  const RobotDescription robot;
  KinematicState s;
  s.head_pitch_rad = 0.5;
  const Eigen::Vector3d axis_down = EgoFromCamera(robot, s).linear().col(2);
  EXPECT_NEAR(axis_down.z(), -std::sin(0.5), 1e-12);
  s.head_pitch_rad = 0.0;
  s.head_yaw_rad = 0.4;
  const Eigen::Vector3d axis_left = EgoFromCamera(robot, s).linear().col(2);
  EXPECT_NEAR(axis_left.y(), std::sin(0.4), 1e-12);
}

TEST(KinematicsTest, OffsetSitsBetweenTorsoAndHead) {
  const RobotDescription robot;
  KinematicState s;
  s.torso_pitch_rad = 0.1;
  s.torso_roll_rad = -0.05;
  s.head_yaw_rad = 0.3;
  s.head_pitch_rad = 0.6;
  KinematicOffset offset;
  offset.translation_m = {0.01, -0.02, 0.015};
  offset.rotation_rad = {0.02, -0.03, 0.04};
  const Eigen::Isometry3d expected = EgoFromTorso(s.torso_roll_rad, s.torso_pitch_rad, s.torso_height_m) *
                                     offset.Transform() * TorsoFromCamera(robot, s.head_yaw_rad, s.head_pitch_rad);
  EXPECT_LT((EgoFromCamera(robot, s, offset).matrix() - expected.matrix()).norm(), 1e-12);
  // A zero offset is the identity.
  EXPECT_LT((KinematicOffset{}.Transform().matrix() - Eigen::Matrix4d::Identity()).norm(), 1e-15);
}

TEST(KinematicsTest, TorsoTiltMovesTheCameraAroundTheTorsoOrigin) {
  const RobotDescription robot;
  KinematicState s;
  s.torso_pitch_rad = 0.2;  // leaning forward
  const Eigen::Vector3d c = EgoFromCamera(robot, s).translation();
  const Eigen::Vector3d upright = EgoFromCamera(robot, KinematicState{}).translation();
  EXPECT_GT(c.x(), upright.x());
  EXPECT_LT(c.z(), upright.z());
  EXPECT_NEAR((c - Eigen::Vector3d(0, 0, s.torso_height_m)).norm(),
              (upright - Eigen::Vector3d(0, 0, s.torso_height_m)).norm(), 1e-12);
}

TEST(KinematicsTest, DescriptionCheckNamesTheField) {
  RobotDescription r;
  std::string why;
  EXPECT_TRUE(r.Check(&why));
  r.torso_height_m = -1;
  EXPECT_FALSE(r.Check(&why));
  EXPECT_NE(why.find("torso_height_m"), std::string::npos);
}

}  // namespace
}  // namespace sv::vision
