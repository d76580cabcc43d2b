#include "vision/geometry/kinematics.h"

#include <cmath>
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

// A robot whose every link has a forward (x) part, so that each translation's place in the chain
// (before or after the joint rotation next to it) moves the camera. The poses below are worked
// out by hand, not through the chain under test.
RobotDescription LeverRobot() {
  RobotDescription r;
  r.torso_height_m = 0.45;
  r.neck_in_torso_m = {0.02, 0.0, 0.27};
  r.head_pitch_in_neck_m = {0.01, 0.0, 0.04};
  r.camera_in_head_m = {0.05, 0.0, 0.05};
  r.camera_mount_pitch_rad = 0.0;
  return r;
}

void ExpectPose(const Eigen::Isometry3d& ego_from_camera, const Eigen::Vector3d& position, const Eigen::Vector3d& optical_axis,
                const Eigen::Vector3d& image_right) {
  EXPECT_LT((ego_from_camera.translation() - position).norm(), 1e-12) << ego_from_camera.translation().transpose();
  EXPECT_LT((ego_from_camera.linear().col(2) - optical_axis).norm(), 1e-12) << ego_from_camera.linear().col(2).transpose();
  EXPECT_LT((ego_from_camera.linear().col(0) - image_right).norm(), 1e-12) << ego_from_camera.linear().col(0).transpose();
}

TEST(KinematicsByHandTest, AtRestTheLinksAddUp) {
  // Torso origin (0, 0, 0.45) + neck (0.02, 0, 0.27) + pitch joint (0.01, 0, 0.04) + camera
  // (0.05, 0, 0.05) = (0.08, 0, 0.81); looking along ego x, image right along ego -y.
  ExpectPose(EgoFromCamera(LeverRobot(), KinematicState{}), {0.08, 0.0, 0.81}, {1, 0, 0}, {0, -1, 0});
}

TEST(KinematicsByHandTest, HeadTurnedLeftAndPitchedStraightDown) {
  KinematicState s;
  s.head_yaw_rad = M_PI / 2;    // Rz(90 deg): x -> y, y -> -x
  s.head_pitch_rad = M_PI / 2;  // Ry(90 deg): x -> -z, z -> x
  // Neck joint: (0, 0, 0.45) + (0.02, 0, 0.27) = (0.02, 0, 0.72), not turned (the yaw is about it).
  // Pitch joint: + Rz (0.01, 0, 0.04) = (0, 0.01, 0.04): (0.02, 0.01, 0.76).
  // Camera: + Rz Ry (0.05, 0, 0.05) = Rz (0.05, 0, -0.05) = (0, 0.05, -0.05): (0.02, 0.06, 0.71).
  // Optical axis (head x): Rz Ry x = Rz (0, 0, -1) = straight down. Image right (head -y):
  // Rz Ry (0, -1, 0) = Rz (0, -1, 0) = (1, 0, 0).
  ExpectPose(EgoFromCamera(LeverRobot(), s), {0.02, 0.06, 0.71}, {0, 0, -1}, {1, 0, 0});
}

TEST(KinematicsByHandTest, TheCameraMountPitchTiltsTheAxisDownAboutTheCamera) {
  RobotDescription r = LeverRobot();
  r.camera_mount_pitch_rad = 0.3;
  // The mount turns the camera about its own centre: it stays at (0.08, 0, 0.81); its axis Ry(0.3) x
  // = (cos 0.3, 0, -sin 0.3) points down, image right stays ego -y.
  ExpectPose(EgoFromCamera(r, KinematicState{}), {0.08, 0.0, 0.81}, {std::cos(0.3), 0.0, -std::sin(0.3)}, {0, -1, 0});
}

TEST(KinematicsByHandTest, TheTorsoTurnsTheWholeHeadAboutTheTorsoOrigin) {
  // The head's links sum to (0.08, 0, 0.36) in the torso frame.
  KinematicState s;
  s.torso_pitch_rad = M_PI / 2;  // lying forward, Ry(90 deg): (0.08, 0, 0.36) -> (0.36, 0, -0.08)
  ExpectPose(EgoFromCamera(LeverRobot(), s), {0.36, 0.0, 0.37}, {0, 0, -1}, {0, -1, 0});
  s = KinematicState{};
  s.torso_roll_rad = M_PI / 2;  // on its right side, Rx(90 deg): y -> z, z -> -y: (0.08, -0.36, 0)
  ExpectPose(EgoFromCamera(LeverRobot(), s), {0.08, -0.36, 0.45}, {1, 0, 0}, {0, 0, -1});
}

}  // namespace
}  // namespace sv::vision
