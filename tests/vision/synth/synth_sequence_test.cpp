// What each rendered frame shows: lighting blocks, fixed time step, a new random robot pose per
// segment with smooth motion inside it, head and torso within their ranges, random access.
#include "vision/synth/synth_sequence.h"

#include <gtest/gtest.h>

#include <cmath>

namespace sv {
namespace {

using vision::Lighting;

vision::SynthSequenceOptions Options(int64_t frames, uint64_t seed = 1) {
  vision::SynthSequenceOptions o;
  o.frames = frames;
  o.seed = seed;
  return o;
}

TEST(SynthSequenceTest, LightingComesInFourEqualConsecutiveBlocks) {
  const vision::SynthSequence seq(Options(10));
  const std::vector<Lighting> expected = {Lighting::kNormal, Lighting::kNormal,  Lighting::kNormal,  Lighting::kPoor,
                                          Lighting::kPoor,   Lighting::kNatural, Lighting::kNatural, Lighting::kNatural,
                                          Lighting::kDark,   Lighting::kDark};
  for (int64_t i = 0; i < 10; ++i) EXPECT_EQ(seq.LightingOf(i), expected[static_cast<size_t>(i)]) << i;
  EXPECT_EQ(seq.LightingsPresent().size(), 4u);
  const vision::SynthSequence two(Options(2));
  EXPECT_EQ(two.LightingsPresent(), (std::vector<Lighting>{Lighting::kNormal, Lighting::kNatural}));  // blocks 0 and 2
  vision::SynthSequenceOptions one = Options(5);
  one.lightings = {Lighting::kNatural};
  const vision::SynthSequence single(one);
  for (int64_t i = 0; i < 5; ++i) EXPECT_EQ(single.LightingOf(i), Lighting::kNatural);
}

TEST(SynthSequenceTest, PosesAreSmoothWithinASegmentAndNewBetweenSegments) {
  vision::SynthSequence seq(Options(40, 3));
  int jumps = 0;
  vision::SynthFrameSpec prev = seq.Frame(0);
  for (int64_t i = 1; i < 40; ++i) {
    const vision::SynthFrameSpec s = seq.Frame(i);
    EXPECT_NEAR(s.stamp_s - prev.stamp_s, 1.0 / 30.0, 1e-12);
    const double moved = std::hypot(s.robot_pose.x_m - prev.robot_pose.x_m, s.robot_pose.y_m - prev.robot_pose.y_m);
    const double yaw_step = std::abs(s.kinematics.head_yaw_rad - prev.kinematics.head_yaw_rad);
    if (i % 10 == 0) {
      jumps += moved > 0.05 || yaw_step > 0.1;
      EXPECT_NE(s.scene.get(), prev.scene.get()) << "a new scene per segment";
    } else {
      EXPECT_LT(moved, 0.02) << i;
      EXPECT_LT(yaw_step, 0.12) << i;
      EXPECT_EQ(s.scene.get(), prev.scene.get()) << i;
    }
    EXPECT_LE(std::abs(s.kinematics.head_yaw_rad), 1.2);
    EXPECT_GE(s.kinematics.head_pitch_rad, 0.1);
    EXPECT_LE(s.kinematics.head_pitch_rad, 1.0);
    EXPECT_LT(std::abs(s.kinematics.torso_roll_rad), 0.05);
    EXPECT_LT(std::abs(s.kinematics.torso_pitch_rad), 0.1);
    EXPECT_LT((s.field_from_camera.matrix() - (s.robot_pose.FieldFromEgo3d() * s.ego_from_camera).matrix()).norm(),
              1e-12);
    prev = s;
  }
  EXPECT_GE(jumps, 2);
}

TEST(SynthSequenceTest, FramesDoNotDependOnTheOrderTheyAreAskedFor) {
  vision::SynthSequence forward(Options(30, 8)), backward(Options(30, 8));
  std::vector<vision::SynthFrameSpec> a, b(30);
  for (int64_t i = 0; i < 30; ++i) a.push_back(forward.Frame(i));
  for (int64_t i = 29; i >= 0; --i) b[static_cast<size_t>(i)] = backward.Frame(i);
  for (size_t i = 0; i < 30; ++i) {
    EXPECT_EQ(a[i].field_from_camera.matrix(), b[i].field_from_camera.matrix()) << i;
    EXPECT_EQ(a[i].illumination.noise_seed, b[i].illumination.noise_seed) << i;
    EXPECT_EQ(a[i].scene->primitives.size(), b[i].scene->primitives.size()) << i;
    ASSERT_EQ(a[i].scene->balls.size(), b[i].scene->balls.size()) << i;
    for (size_t k = 0; k < a[i].scene->balls.size(); ++k)
      EXPECT_EQ(a[i].scene->balls[k].center_in_field, b[i].scene->balls[k].center_in_field);
  }
}

TEST(SynthSequenceTest, OwnBodyStandsAtTheRobotAndStepsWhenWalking) {
  vision::SynthSequence seq(Options(40, 3));
  double widest = 0.0;
  for (int64_t i = 0; i < 40; ++i) {
    const vision::SynthFrameSpec s = seq.Frame(i);
    ASSERT_FALSE(s.own_body.empty()) << i;
    const Eigen::Isometry3d ego_from_field = s.robot_pose.FieldFromEgo3d().inverse();
    const Eigen::Vector3d left = ego_from_field * s.own_body.field_from_foot[0].translation();
    const Eigen::Vector3d right = ego_from_field * s.own_body.field_from_foot[1].translation();
    EXPECT_NEAR(left.y(), 0.07, 1e-9) << i;
    EXPECT_NEAR(right.y(), -0.07, 1e-9) << i;
    EXPECT_NEAR(0.5 * (left.x() + right.x()), 0.02, 1e-9) << i;
    const double stride = left.x() - right.x();
    EXPECT_LE(std::abs(stride), 0.05 + 1e-9) << i;
    widest = std::max(widest, std::abs(stride));
    for (const vision::Primitive& p : s.own_body.primitives) EXPECT_TRUE(vision::IsOwnBodyId(p.id));
    for (const vision::SceneRobot& r : s.scene->robots) EXPECT_FALSE(vision::IsOwnBodyId(r.body_id));
  }
  EXPECT_GT(widest, 0.02) << "the feet alternate while walking";
}

TEST(SynthSequenceTest, ScenesHaveTheIssuesObjects) {
  vision::SynthSequence seq(Options(200, 4));
  int multi_ball = 0;
  for (int64_t i = 0; i < 200; i += 10) {
    const vision::Scene& s = *seq.Frame(i).scene;
    EXPECT_GE(s.balls.size(), 1u);
    EXPECT_LE(s.balls.size(), 3u);
    multi_ball += s.balls.size() > 1;
    EXPECT_GE(s.robots.size(), 2u);
    EXPECT_LE(s.robots.size(), 4u);
    EXPECT_EQ(s.goal_posts.size(), 4u);
    for (const auto& b : s.balls) EXPECT_NEAR(b.radius_m, 0.1, 1e-12);
  }
  EXPECT_GT(multi_ball, 0) << "sometimes more than one ball";
}

TEST(SynthSequenceTest, LightingConditionsShareTheScene) {
  // The same seed rendered under one condition or under another: same poses and objects.
  vision::SynthSequenceOptions a = Options(20, 6), b = Options(20, 6);
  a.lightings = {Lighting::kNormal};
  b.lightings = {Lighting::kDark};
  vision::SynthSequence sa(a), sb(b);
  for (int64_t i = 0; i < 20; i += 7) {
    const auto fa = sa.Frame(i), fb = sb.Frame(i);
    EXPECT_EQ(fa.field_from_camera.matrix(), fb.field_from_camera.matrix());
    EXPECT_EQ(fa.scene->primitives.size(), fb.scene->primitives.size());
    EXPECT_TRUE(fb.illumination.spot);
    EXPECT_EQ(fb.illumination.ambient, 0.0f);
    EXPECT_FALSE(fa.illumination.spot);
  }
}

}  // namespace
}  // namespace sv
