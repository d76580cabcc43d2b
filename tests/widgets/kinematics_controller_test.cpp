// The Kinematics panel's logic without its widgets (kinematics_controller.h): what a frame must
// have to be clicked on, snapping and free points, the field file, the robot's pose following the
// frame or the user, the recording's robot config as the default start, saving offsets into an
// existing robot config.
#include "widgets/panels/kinematics/kinematics_controller.h"

#include <gtest/gtest.h>

#include "tests/support/test_paths.h"
#include "tests/widgets/kinematics_test_support.h"
#include "tests/widgets/widgets_test_support.h"
#include "vision/geometry/field_file.h"
#include "widgets/live/live_controller.h"

namespace sv::widgets {
namespace {

namespace fs = std::filesystem;

class KinematicsControllerTest : public ::testing::Test {
 protected:
  void SetUp() override {
    live_ = std::make_unique<LiveController>(std::nullopt, vision::PipelineConfig{});
    ASSERT_EQ(live_->Open(QString::fromStdString(test::OffsetRecording().folder.string()), false), QString());
    ASSERT_TRUE(test::WaitFor([&] { return live_->current() != nullptr; }));
    controller_ = std::make_unique<KinematicsController>(live_.get());
  }
  void TearDown() override {
    controller_.reset();
    live_.reset();
  }
  std::unique_ptr<LiveController> live_;
  std::unique_ptr<KinematicsController> controller_;
};

TEST_F(KinematicsControllerTest, TheRecordingsRobotConfigIsTheDefaultStart) {
  EXPECT_EQ(controller_->robot_path(), test::OffsetRecording().folder / "robot.yaml");
  EXPECT_EQ(controller_->start().translation_m, test::OffsetRecording().truth.offset.translation_m);
  EXPECT_FALSE(controller_->result().has_value());
  ASSERT_EQ(controller_->OpenRobotConfig(test::OffsetRecording().nominal), QString());
  EXPECT_EQ(controller_->start().translation_m, Eigen::Vector3d::Zero());
  EXPECT_FALSE(controller_->OpenRobotConfig("/nonexistent/robot.yaml").isEmpty());
}

TEST_F(KinematicsControllerTest, OnlyFramesWithACalibratedCameraAndKinematicsCanBeClicked) {
  LiveFrame f = *live_->current();
  f.frame.kinematics.reset();
  EXPECT_FALSE(controller_->Begin(f, {100, 100}).isEmpty());
  EXPECT_FALSE(controller_->pending().has_value());
  f = *live_->current();
  f.stand_in = true;
  EXPECT_FALSE(controller_->Begin(f, {100, 100}).isEmpty());
  f = *live_->current();
  EXPECT_EQ(controller_->Begin(f, {100, 100}), QString());
  ASSERT_TRUE(controller_->pending().has_value());
  EXPECT_EQ(controller_->pending()->head_yaw_rad, f.frame.kinematics->head_yaw_rad);
  EXPECT_EQ(controller_->pending()->ego_from_torso.matrix(), f.frame.ego_from_torso->matrix()) << "the recorded T_ego_torso";
  controller_->CancelPending();
  EXPECT_FALSE(controller_->pending().has_value());
  EXPECT_EQ(controller_->Complete({0, 0}), -1) << "no first click, no correspondence";
}

TEST_F(KinematicsControllerTest, FieldClicksSnapWithinTheRadiusElseAreFreePoints) {
  const LiveFrame f = *live_->current();
  ASSERT_EQ(controller_->Begin(f, {200, 300}), QString());
  EXPECT_EQ(controller_->Complete({0.1, 0.12}), 0);
  EXPECT_EQ(controller_->correspondences()[0].name, "centre mark");
  ASSERT_EQ(controller_->Begin(f, {220, 300}), QString());
  EXPECT_EQ(controller_->Complete({1.0, 1.0}), 1);
  EXPECT_FALSE(controller_->correspondences()[1].feature.has_value());
  EXPECT_EQ(controller_->correspondences()[1].name, "(1.00, 1.00)");
  EXPECT_EQ(controller_->correspondences()[1].field_m, Eigen::Vector2d(1.0, 1.0));
  controller_->SetSnapRadius(0.05);
  ASSERT_EQ(controller_->Begin(f, {240, 300}), QString());
  controller_->Complete({0.1, 0.12});
  EXPECT_FALSE(controller_->correspondences()[2].feature.has_value()) << "beyond the smaller radius";
  // Undo takes the last one back, redo returns it; Remove is one step for several rows.
  controller_->undo_stack()->undo();
  EXPECT_EQ(controller_->correspondences().size(), 2u);
  controller_->undo_stack()->redo();
  EXPECT_EQ(controller_->correspondences().size(), 3u);
  controller_->Remove({0, 2});
  ASSERT_EQ(controller_->correspondences().size(), 1u);
  EXPECT_EQ(controller_->correspondences()[0].name, "(1.00, 1.00)");
  controller_->undo_stack()->undo();
  ASSERT_EQ(controller_->correspondences().size(), 3u);
  EXPECT_EQ(controller_->correspondences()[0].name, "centre mark");
  EXPECT_EQ(controller_->correspondences()[2].pixel, Eigen::Vector2d(240, 300));
}

TEST_F(KinematicsControllerTest, AFieldFileMovesTheFeatures) {
  test::ScratchDir dir;
  vision::FieldDimensions venue;
  venue.length_m = 8.0;
  ASSERT_TRUE(vision::WriteFieldFile(dir / "venue.yaml", venue).ok());
  ASSERT_EQ(controller_->OpenFieldFile(dir / "venue.yaml"), QString());
  EXPECT_EQ(controller_->field().length_m, 8.0);
  ASSERT_EQ(controller_->Begin(*live_->current(), {200, 300}), QString());
  controller_->Complete({4.1, 3.05});
  ASSERT_TRUE(controller_->correspondences()[0].feature.has_value());
  EXPECT_EQ(controller_->correspondences()[0].feature->name(), "corner opponent left");
  EXPECT_EQ(controller_->correspondences()[0].field_m, Eigen::Vector2d(4.0, 3.0));
  test::WriteText(dir / "bad.yaml", "length_m: 9\nbogus: 1\n");
  EXPECT_TRUE(controller_->OpenFieldFile(dir / "bad.yaml").contains(QStringLiteral("bogus")));
  EXPECT_EQ(controller_->field().length_m, 8.0) << "a bad file changes nothing";
}

TEST_F(KinematicsControllerTest, ThePoseFollowsTheFrameUntilTheUserSetsOne) {
  const LiveFrame& f = *live_->current();
  ASSERT_TRUE(f.frame.robot_pose.has_value());
  EXPECT_TRUE(controller_->follow_frame_pose());
  EXPECT_EQ(controller_->PoseFor(f).x_m, f.frame.robot_pose->x_m);
  controller_->SetPose({1.0, 2.0, 0.5});
  EXPECT_FALSE(controller_->follow_frame_pose());
  EXPECT_EQ(controller_->PoseFor(f).x_m, 1.0);
  ASSERT_EQ(controller_->Begin(f, {200, 300}), QString());
  controller_->Complete({0.0, 0.0});
  EXPECT_EQ(controller_->correspondences()[0].robot_pose.y_m, 2.0) << "the pose in force";
  controller_->SetFollowFramePose(true);
  EXPECT_EQ(controller_->PoseFor(f).x_m, f.frame.robot_pose->x_m);
}

TEST_F(KinematicsControllerTest, SavingTheOffsetsKeepsTheTargetFilesOtherKeys) {
  test::ScratchDir dir;
  vision::RobotConfig other;
  other.description.name = "another robot";
  other.description.torso_height_m = 0.5;
  ASSERT_TRUE(vision::WriteRobotConfig(dir / "other.yaml", other).ok());
  vision::KinematicOffset start;
  start.translation_m = {0.001, 0.002, 0.003};
  controller_->SetStart(start);
  ASSERT_EQ(controller_->SaveOffsets(dir / "other.yaml"), QString());  // no result yet: the start offsets
  auto back = vision::ReadRobotConfig(dir / "other.yaml");
  ASSERT_TRUE(back.ok()) << back.error();
  EXPECT_EQ(back->description.name, "another robot");
  EXPECT_EQ(back->description.torso_height_m, 0.5);
  EXPECT_EQ(back->offset.translation_m, start.translation_m);
  EXPECT_FALSE(controller_->SaveOffsets("/nonexistent/dir/robot.yaml").isEmpty());
}

}  // namespace
}  // namespace sv::widgets
