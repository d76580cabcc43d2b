// Scoring one real frame's detections against its labels, on hand-made detections and labels:
// points in (widened) boxes per class, the field boundary's IoU with the mask's field, the
// on-field objects inside the boundary, the field lines against the mask's line pixels.
#include "vision/evaluation/real_scorer.h"

#include <gtest/gtest.h>

namespace sv::vision {
namespace {

cv::Point2d NoPad(const cv::Rect2d&) { return {0, 0}; }
cv::Point2d Pad5(const cv::Rect2d&) { return {5, 5}; }

TEST(RealScorerTest, PointsInBoxesOfTheirClass) {
  const std::vector<LabelBox> boxes = {
      {1, cv::Rect2d(10, 10, 10, 10)}, {1, cv::Rect2d(50, 10, 10, 10)}, {2, cv::Rect2d(80, 80, 10, 10)}};
  // One in the first box (on its edge: closed), one twice in the second, one in the class-2 box
  // (false for class 1), one nowhere.
  const std::vector<cv::Point2d> points = {{20, 20}, {55, 15}, {56, 16}, {85, 85}, {0, 0}};
  const BoxScore s = ScorePointsInBoxes(points, boxes, 1, NoPad);
  EXPECT_EQ(s.labelled, 2);
  EXPECT_EQ(s.found, 2);
  EXPECT_EQ(s.detections, 5);
  EXPECT_EQ(s.false_detections, 2);
  EXPECT_DOUBLE_EQ(s.FalseShare(), 0.4);
  // Widened boxes take a near miss.
  EXPECT_EQ(ScorePointsInBoxes({{24, 15}}, boxes, 1, NoPad).found, 0);
  EXPECT_EQ(ScorePointsInBoxes({{24, 15}}, boxes, 1, Pad5).found, 1);
  // A class the dataset lacks (-1) has no labels: every point is false.
  const BoxScore none = ScorePointsInBoxes(points, boxes, -1, NoPad);
  EXPECT_EQ(none.labelled, 0);
  EXPECT_EQ(none.false_detections, 5);
  EXPECT_EQ(none.FoundShare(), 0.0);
}

TEST(RealScorerTest, OneFrameAgainstItsMaskAndBoxes) {
  const cv::Size size(100, 80);
  // Field: the lower half (rows 40..79), with a line along row 60.
  cv::Mat seg = cv::Mat::zeros(size, CV_8U);
  seg(cv::Rect(0, 40, 100, 40)).setTo(kSegmentationField);
  seg(cv::Rect(0, 59, 100, 3)).setTo(kSegmentationLines);
  const RealClassMap classes = ClassMapOf(RealDataset::kBitBots);        // 0 ball, 1 post, 2 robot
  const std::vector<LabelBox> boxes = {{0, cv::Rect2d(20, 50, 6, 6)},    // ball, foot (23, 56) inside
                                       {2, cv::Rect2d(60, 10, 10, 25)},  // robot, foot (65, 35): 5 px above the field
                                       {1, cv::Rect2d(90, 20, 2, 20)}};  // post
  Detections d;
  d.pose_known = false;
  d.field_boundary.found = true;
  d.field_boundary.polygon_px = {{0, 40}, {99, 40}, {99, 79}, {0, 79}};
  BallDetection ball;
  ball.center_px = {23, 53};
  d.balls = {ball};
  BallCandidate c1, c2;
  c1.center_px = {23, 53};
  c2.center_px = {5, 5};
  d.ball_candidates = {c1, c2};
  ObstacleDetection robot;
  robot.foot_px = {65, 36};
  d.obstacles = {robot};
  GoalPostDetection post;
  post.base_px = {91, 44};  // below the box, within 15 % of its height (at least 6 px)
  d.goal_posts = {post};
  LineDetection line;
  line.a_px = {0, 60};
  line.b_px = {99, 60};
  d.lines = {line};

  const RealScore s = ScoreRealFrame(d, size, boxes, seg, classes, {});
  EXPECT_EQ(s.frames, 1);
  EXPECT_EQ(s.field_boundary.with_mask, 1);
  EXPECT_NEAR(s.field_boundary.iou_sum, 1.0, 1e-9);
  EXPECT_EQ(s.field_boundary.found, 1);
  EXPECT_EQ(s.field_boundary.objects, 2);
  EXPECT_EQ(s.field_boundary.objects_inside, 2);  // the robot's foot is within 10 px
  EXPECT_EQ(s.balls.found, 1);
  EXPECT_EQ(s.ball_candidates.found, 1);
  EXPECT_EQ(s.ball_candidates.false_detections, 1);
  EXPECT_EQ(s.robots.found, 1);
  EXPECT_EQ(s.goal_posts.found, 1);
  EXPECT_EQ(s.goal_posts.false_detections, 0);
  EXPECT_EQ(s.line_frames, 1);
  EXPECT_DOUBLE_EQ(s.lines.Precision(), 1.0);
  EXPECT_DOUBLE_EQ(s.lines.Recall(), 1.0);

  // A boundary over the sky: IoU 0, a false boundary; without a mask no IoU and no line score.
  Detections sky = d;
  sky.field_boundary.polygon_px = {{0, 0}, {99, 0}, {99, 30}, {0, 30}};
  const RealScore f = ScoreRealFrame(sky, size, boxes, seg, classes, {});
  EXPECT_EQ(f.field_boundary.found, 0);
  EXPECT_EQ(f.field_boundary.false_detections, 1);
  EXPECT_EQ(f.field_boundary.objects_inside, 1);  // the robot's foot, 5 px below the sky polygon
  const RealScore no_mask = ScoreRealFrame(d, size, boxes, cv::Mat(), classes, {});
  EXPECT_EQ(no_mask.field_boundary.with_mask, 0);
  EXPECT_EQ(no_mask.line_frames, 0);
  EXPECT_EQ(no_mask.lines.segments, 0);
  // Sums over frames.
  RealScore sum = s;
  sum += f;
  EXPECT_EQ(sum.frames, 2);
  EXPECT_EQ(sum.field_boundary.with_mask, 2);
  EXPECT_NEAR(sum.field_boundary.MeanIou(), 0.5, 1e-9);
  EXPECT_EQ(sum.balls.found, 2);
}

TEST(RealScorerTest, OptionsAreChecked) {
  RealScoreOptions o;
  EXPECT_TRUE(o.Check());
  std::string why;
  o.boundary_false_iou = 0.9;
  EXPECT_FALSE(o.Check(&why));
  EXPECT_NE(why.find("boundary_false_iou"), std::string::npos);
  o = {};
  o.lines.tolerance_px = -1;
  EXPECT_FALSE(o.Check(&why));
  EXPECT_NE(why.find("lines.tolerance_px"), std::string::npos);
}

}  // namespace
}  // namespace sv::vision
