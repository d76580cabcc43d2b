// The Kinematics panel's correspondences as a value (correspondences.h): the ego point follows
// from the field point and the robot's pose; the solver's samples and the file's samples say the
// same; a file written from them comes back with its frames and features.
#include "widgets/panels/kinematics/correspondences.h"

#include <gtest/gtest.h>

#include <cmath>

namespace sv::widgets {
namespace {

Correspondence Make(const vision::FieldFeature& f, int64_t frame, const vision::FieldPose& pose) {
  Correspondence c;
  c.feature = f;
  c.name = f.name();
  c.frame_index = frame;
  c.frame_name = "frames/000012.png";
  c.pixel = {312.25, 201.5};
  c.field_m = f.position_m;
  c.robot_pose = pose;
  c.ego_from_torso = vision::EgoFromTorso(0.01, -0.02, 0.45);
  c.head_yaw_rad = 0.3;
  c.head_pitch_rad = 0.6;
  return c;
}

TEST(KinematicsCorrespondencesTest, TheEgoPointFollowsFromThePoseAndSamplesSayTheSame) {
  const auto features = vision::FieldFeatures(vision::FieldDimensions{});
  const vision::FieldFeature& mark = features[0];  // centre mark (0, 0)
  ASSERT_EQ(mark.name(), "centre mark");
  // Robot 2 m behind the centre mark, facing +y (turned left by 90 deg): the mark is 2 m to its right.
  const Correspondence c = Make(mark, 12, {0.0, -2.0, M_PI / 2});
  EXPECT_NEAR(c.ground_in_ego().x(), 2.0, 1e-12);
  EXPECT_NEAR(c.ground_in_ego().y(), 0.0, 1e-12);
  EXPECT_EQ(c.label(), "frame 12: centre mark");

  Correspondences set;
  set.Insert(0, c);
  set.Insert(0, Make(features[5], 3, {1.0, 0.5, -0.4}));
  ASSERT_EQ(set.size(), 2u);
  EXPECT_EQ(set[1].frame_index, 12) << "inserted before";
  const vision::RobotDescription robot;
  const auto samples = set.Samples(robot);
  const auto file = set.FileSamples();
  ASSERT_EQ(samples.size(), 2u);
  for (size_t i = 0; i < 2; ++i) {
    EXPECT_EQ(samples[i].name, set[i].label());
    EXPECT_EQ(samples[i].pixel, set[i].pixel);
    EXPECT_EQ(samples[i].ground_in_ego, set[i].ground_in_ego());
    EXPECT_EQ(file[i].field_in_ego, set[i].ground_in_ego());
    EXPECT_EQ(*file[i].head_yaw_rad, set[i].head_yaw_rad);
    EXPECT_LT((samples[i].torso_from_camera.matrix() -
               vision::TorsoFromCamera(robot, set[i].head_yaw_rad, set[i].head_pitch_rad).matrix()).norm(), 1e-12);
    // What the CLI does with the file's sample is what the panel solves.
    const auto via_file = calibration::ToKinematicSamples({file[i]}, robot);
    EXPECT_LT((via_file[0].torso_from_camera.matrix() - samples[i].torso_from_camera.matrix()).norm(), 1e-12);
    EXPECT_EQ(via_file[0].name, samples[i].name);
  }
  set.Remove(0);
  EXPECT_EQ(set.size(), 1u);
  EXPECT_EQ(set[0].frame_index, 12);
}

TEST(KinematicsCorrespondencesTest, FromAFileTheFramesAndFeaturesComeBack) {
  const auto features = vision::FieldFeatures(vision::FieldDimensions{});
  Correspondences set;
  set.Insert(0, Make(features[3], 7, {0.5, 0.0, 0.0}));
  Correspondence free = Make(features[3], -1, {});
  free.feature.reset();
  free.name = "my post";
  set.Insert(1, free);
  std::vector<calibration::CorrespondenceSample> file = set.FileSamples();
  file.push_back(file[0]);
  file.back().name = "";  // unnamed: "sample 2"
  int refused = 0;
  const Correspondences back = Correspondences::FromFile(file, features, &refused);
  EXPECT_EQ(refused, -1);
  ASSERT_EQ(back.size(), 3u);
  EXPECT_EQ(back[0].frame_index, 7);
  ASSERT_TRUE(back[0].feature.has_value());
  EXPECT_EQ(back[0].feature->name(), features[3].name());
  EXPECT_FALSE(back[0].pose_known);
  EXPECT_EQ(back[0].ground_in_ego(), set[0].ground_in_ego()) << "the ego point is what the file keeps";
  EXPECT_EQ(back[1].frame_index, -1);
  EXPECT_EQ(back[1].name, "my post");
  EXPECT_FALSE(back[1].feature.has_value());
  EXPECT_EQ(back[2].name, "sample 2");
  // A sample with T_torso_camera instead of head angles cannot be kept as head angles.
  file[1].head_yaw_rad.reset();
  file[1].head_pitch_rad.reset();
  file[1].torso_from_camera = Eigen::Isometry3d::Identity();
  const Correspondences partial = Correspondences::FromFile(file, features, &refused);
  EXPECT_EQ(refused, 1);
  EXPECT_EQ(partial.size(), 2u);
}

}  // namespace
}  // namespace sv::widgets
