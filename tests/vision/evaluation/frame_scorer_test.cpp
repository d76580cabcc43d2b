// ScoreFrame on the hand-made scene of tests/support/evaluation_fixture.h: perfect, empty,
// shifted just inside / just outside every tolerance, and false-positive cases.
#include "vision/evaluation/frame_scorer.h"

#include <gtest/gtest.h>

#include <cmath>

#include "tests/support/evaluation_fixture.h"
#include "vision/core/error.h"

namespace sv {
namespace {

using Eigen::Vector2d;
using vision::Feature;
using vision::FeatureScore;

class FrameScorerTest : public ::testing::Test {
 protected:
  vision::FrameScore Score(const vision::Detections& d) const {
    return vision::ScoreFrame(truth_, d, mask_, marks_, options_);
  }
  FeatureScore Score(const vision::Detections& d, Feature f) const { return Score(d).features[f]; }
  vision::Detections Empty() const { return test::EmptyDetections(truth_.index); }
  vision::Detections WithLine(Vector2d a, Vector2d b) const {
    vision::Detections d = Empty();
    vision::LineDetection l;
    l.a_m = a;
    l.b_m = b;
    d.lines.push_back(l);
    return d;
  }

  vision::FrameTruth truth_ = test::SceneTruth(0);
  cv::Mat mask_ = test::SceneFieldMask();
  std::vector<vision::FieldSegment> marks_ = test::SceneMarks();
  vision::EvaluationOptions options_;
};

FeatureScore Counts(int64_t instances, int64_t found, int64_t fp, int64_t frames, int64_t detections) {
  FeatureScore s;
  s.instances = instances;
  s.found = found;
  s.false_positives = fp;
  s.frames = frames;
  s.detections = detections;
  return s;
}

TEST_F(FrameScorerTest, PerfectDetectionsFindEveryObservableInstanceWithoutFalsePositives) {
  const auto s = Score(test::PerfectDetections(truth_));
  EXPECT_EQ(s.features[Feature::kFieldBoundary], Counts(1, 1, 0, 1, 1));
  EXPECT_EQ(s.features[Feature::kBall], Counts(1, 1, 0, 1, 1));
  EXPECT_EQ(s.features[Feature::kFieldLines], Counts(2, 2, 0, 1, 2));
  EXPECT_EQ(s.features[Feature::kCentreCircle], Counts(1, 1, 0, 1, 1));
  EXPECT_EQ(s.features[Feature::kGoalPosts], Counts(2, 2, 0, 1, 2));
  EXPECT_EQ(s.features[Feature::kRobots], Counts(1, 1, 0, 1, 1));
  ASSERT_TRUE(s.boundary_iou.has_value());
  EXPECT_DOUBLE_EQ(*s.boundary_iou, 1.0);
  for (const Feature f : vision::kAllFeatures) EXPECT_DOUBLE_EQ(s.features[f].SuccessRate(), 1.0) << FeatureKey(f);
}

TEST_F(FrameScorerTest, EmptyDetectionsFindNothing) {
  const auto s = Score(Empty());
  EXPECT_EQ(s.features[Feature::kFieldBoundary], Counts(1, 0, 0, 1, 0));
  EXPECT_EQ(s.features[Feature::kBall], Counts(1, 0, 0, 1, 0));
  EXPECT_EQ(s.features[Feature::kFieldLines], Counts(2, 0, 0, 1, 0));
  EXPECT_EQ(s.features[Feature::kCentreCircle], Counts(1, 0, 0, 1, 0));
  EXPECT_EQ(s.features[Feature::kGoalPosts], Counts(2, 0, 0, 1, 0));
  EXPECT_EQ(s.features[Feature::kRobots], Counts(1, 0, 0, 1, 0));
  EXPECT_FALSE(s.boundary_iou.has_value());
  for (const Feature f : vision::kAllFeatures) EXPECT_EQ(s.features[f].SuccessRate(), 0.0) << FeatureKey(f);
}

TEST_F(FrameScorerTest, NothingObservableMeansNoInstancesNoFramesAndZeroRate) {
  vision::FrameTruth t = truth_;
  t.field_boundary.observable = false;
  for (auto& b : t.balls) b.observable = false;
  for (auto& l : t.lines) l.observable = false;
  t.centre_circle->observable = false;
  for (auto& g : t.goal_posts) g.observable = false;
  for (auto& r : t.robots) r.observable = false;
  vision::Detections d = test::PerfectDetections(truth_);  // detections of the (now unobservable) objects
  const auto s = vision::ScoreFrame(t, d, mask_, marks_, options_);
  for (const Feature f : vision::kAllFeatures) {
    EXPECT_EQ(s.features[f].instances, 0) << FeatureKey(f);
    EXPECT_EQ(s.features[f].frames, 0) << FeatureKey(f);
    EXPECT_EQ(s.features[f].SuccessRate(), 0.0) << FeatureKey(f);
    // Matching an unobservable instance is not a false positive.
    EXPECT_EQ(s.features[f].false_positives, 0) << FeatureKey(f);
  }
}

// Field boundary: the field is rows 200..479 (280 rows); a polygon from row r covers 480 - r rows,
// so IoU = (480 - r) / 280 and 0.85 lies at r = 242.
TEST_F(FrameScorerTest, BoundaryIouJustAboveAndJustBelowThreshold) {
  vision::Detections d = Empty();
  d.field_boundary.found = true;
  d.field_boundary.polygon_px = test::BoundaryFromRow(241);
  auto s = Score(d);
  EXPECT_NEAR(*s.boundary_iou, 239.0 / 280.0, 1e-9);
  EXPECT_EQ(s.features[Feature::kFieldBoundary], Counts(1, 1, 0, 1, 1));
  d.field_boundary.polygon_px = test::BoundaryFromRow(243);
  s = Score(d);
  EXPECT_NEAR(*s.boundary_iou, 237.0 / 280.0, 1e-9);
  // Below 0.85 but overlapping the field: a miss, not a false positive.
  EXPECT_EQ(s.features[Feature::kFieldBoundary], Counts(1, 0, 0, 1, 1));
}

TEST_F(FrameScorerTest, BoundaryMatchingNothingIsAFalsePositive) {
  vision::Detections d = Empty();
  d.field_boundary.found = true;
  d.field_boundary.polygon_px = {{0, 0}, {639, 0}, {639, 150}, {0, 150}};  // the sky
  auto s = Score(d);
  EXPECT_DOUBLE_EQ(*s.boundary_iou, 0.0);
  EXPECT_EQ(s.features[Feature::kFieldBoundary], Counts(1, 0, 1, 1, 1));
  // IoU just above / below the false-positive threshold (0.1 = 28 of 280 rows): 29 rows, 27 rows.
  d.field_boundary.polygon_px = test::BoundaryFromRow(451);
  EXPECT_EQ(Score(d, Feature::kFieldBoundary).false_positives, 0);
  d.field_boundary.polygon_px = test::BoundaryFromRow(453);
  EXPECT_EQ(Score(d, Feature::kFieldBoundary).false_positives, 1);
  // Found with a degenerate polygon: no area, matches nothing.
  d.field_boundary.polygon_px = {{0, 300}, {639, 300}};
  EXPECT_EQ(Score(d, Feature::kFieldBoundary), Counts(1, 0, 1, 1, 1));
}

TEST_F(FrameScorerTest, BoundaryWhereNoFieldIsVisibleIsAFalsePositive) {
  vision::FrameTruth t = truth_;
  t.field_boundary.observable = false;
  t.field_boundary.area_fraction = 0;
  vision::Detections d = Empty();
  d.field_boundary.found = true;
  d.field_boundary.polygon_px = test::BoundaryFromRow(200);
  const auto s = vision::ScoreFrame(t, d, cv::Mat::zeros(480, 640, CV_8UC1), marks_, options_);
  EXPECT_EQ(s.features[Feature::kFieldBoundary], Counts(0, 0, 1, 0, 1));
}

TEST_F(FrameScorerTest, BallWithinTheTrueRadiusMatchesJustOutsideIsAFalsePositive) {
  vision::Detections d = Empty();
  d.balls.push_back({{320 + 11.9, 360}, 12, {0, 0}, 1});
  EXPECT_EQ(Score(d, Feature::kBall), Counts(1, 1, 0, 1, 1));
  d.balls[0].center_px = {320, 360 - 12.1};
  EXPECT_EQ(Score(d, Feature::kBall), Counts(1, 0, 1, 1, 1));
  // Diagonal, inside: |(8.4, 8.4)| = 11.88.
  d.balls[0].center_px = {328.4, 368.4};
  EXPECT_EQ(Score(d, Feature::kBall).found, 1);
}

TEST_F(FrameScorerTest, BallDuplicatesAndUnobservableMatchesAreNeitherSuccessNorFalsePositive) {
  vision::Detections d = Empty();
  d.balls.push_back({{322, 360}, 12, {0, 0}, 1});  // the observable ball
  d.balls.push_back({{318, 361}, 12, {0, 0}, 1});  // a second detection of it
  d.balls.push_back({{104, 300}, 8, {0, 0}, 1});   // the unobservable ball
  d.balls.push_back({{600, 50}, 8, {0, 0}, 1});    // nothing there
  EXPECT_EQ(Score(d, Feature::kBall), Counts(1, 1, 1, 1, 4));
}

TEST_F(FrameScorerTest, UnprojectedTrueBallMatchesNothing) {
  vision::FrameTruth t = truth_;
  t.balls[1].projected = false;  // centre behind the camera: center_px means nothing
  t.balls[1].center_px = {0, 0};
  t.balls[1].radius_px = 0;
  vision::Detections d = Empty();
  d.balls.push_back({{0, 0}, 5, {0, 0}, 1});
  EXPECT_EQ(vision::ScoreFrame(t, d, mask_, marks_, options_).features[Feature::kBall], Counts(1, 0, 1, 1, 1));
}

TEST_F(FrameScorerTest, WithoutAPoseOnlyImageFeaturesAreScored) {
  vision::Detections d = test::PerfectDetections(truth_);
  d.pose_known = false;
  d.goal_posts.push_back({{0, 0}, {0, 0}, {0, 0}, 1});  // ego zero: would be a false positive
  const auto s = Score(d);
  EXPECT_EQ(s.features[Feature::kFieldBoundary].found, 1);
  EXPECT_EQ(s.features[Feature::kBall].found, 1);
  for (const Feature f : {Feature::kFieldLines, Feature::kCentreCircle, Feature::kGoalPosts, Feature::kRobots}) {
    EXPECT_EQ(s.features[f].found, 0) << FeatureKey(f);
    EXPECT_EQ(s.features[f].false_positives, 0) << FeatureKey(f);
    EXPECT_EQ(s.features[f].detections, 0) << FeatureKey(f);
  }
}

TEST_F(FrameScorerTest, OneDetectionSatisfiesAtMostOneBall) {
  vision::FrameTruth t = truth_;
  t.balls[1] = t.balls[0];
  t.balls[1].center_px = {330, 360};  // a second observable ball, 10 px away
  vision::Detections d = Empty();
  d.balls.push_back({{325, 360}, 12, {0, 0}, 1});  // within both radii
  auto s = vision::ScoreFrame(t, d, mask_, marks_, options_).features[Feature::kBall];
  EXPECT_EQ(s, Counts(2, 1, 0, 1, 1));
  d.balls.push_back({{331, 360}, 12, {0, 0}, 1});
  s = vision::ScoreFrame(t, d, mask_, marks_, options_).features[Feature::kBall];
  EXPECT_EQ(s, Counts(2, 2, 0, 1, 2));
}

TEST_F(FrameScorerTest, LineDistanceJustInsideAndJustOutside) {
  // Piece 0: x = 3, y in [-1.5, 1.5].
  EXPECT_EQ(Score(WithLine({3.14, -1.5}, {3.14, 1.5}), Feature::kFieldLines), Counts(2, 1, 0, 1, 1));
  EXPECT_EQ(Score(WithLine({3.16, -1.5}, {3.16, 1.5}), Feature::kFieldLines), Counts(2, 0, 1, 1, 1));
}

TEST_F(FrameScorerTest, LineAngleJustInsideAndJustOutside) {
  auto rotated = [&](double deg) {
    const double r = deg * M_PI / 180.0;
    const Vector2d c(3, 0), half(-1.5 * std::sin(r), 1.5 * std::cos(r));  // about the piece's midpoint
    return WithLine(c - half, c + half);
  };
  // 9.5 deg: the middle |y| <= 0.15 / sin(9.5 deg) = 0.91 m lies within 0.15 m: 61 % of the piece.
  EXPECT_EQ(Score(rotated(9.5), Feature::kFieldLines), Counts(2, 1, 0, 1, 1));
  EXPECT_EQ(Score(rotated(10.5), Feature::kFieldLines), Counts(2, 0, 1, 1, 1));
  // Small rotations far off 10 deg, but whose ends leave the 0.15 m band: 8 deg covers 0.15/sin 8 = 1.08 m
  // each side (72 %).
  EXPECT_EQ(Score(rotated(8.0), Feature::kFieldLines).found, 1);
}

TEST_F(FrameScorerTest, LineCoverageJustAboveAndJustBelowHalf) {
  EXPECT_EQ(Score(WithLine({3, -1.5}, {3, 0.06}), Feature::kFieldLines), Counts(2, 1, 0, 1, 1));   // 52 %
  EXPECT_EQ(Score(WithLine({3, -1.5}, {3, -0.06}), Feature::kFieldLines), Counts(2, 0, 0, 1, 1));  // 48 %
  // A detection running past the piece's end covers only the piece itself.
  EXPECT_EQ(Score(WithLine({3, 0.1}, {3, 2.9}), Feature::kFieldLines).found, 0);  // 1.4 of 3 m
}

TEST_F(FrameScorerTest, LineCoverageIsTheUnionOfDetections) {
  vision::Detections d = WithLine({3, -1.5}, {3, -0.7});
  d.lines.push_back(d.lines[0]);
  d.lines[1].a_m = {3, -0.7};
  d.lines[1].b_m = {3, 0.1};  // together 1.6 m of 3 m
  EXPECT_EQ(Score(d, Feature::kFieldLines), Counts(2, 1, 0, 1, 2));
  d.lines[1] = d.lines[0];  // the same 0.8 m twice
  d.lines[1].a_m.x() = 3.05;
  d.lines[1].b_m.x() = 3.05;
  EXPECT_EQ(Score(d, Feature::kFieldLines), Counts(2, 0, 0, 1, 2));
}

TEST_F(FrameScorerTest, ALineBridgingAnOccluderFindsBothPiecesOfThatLineOnly) {
  vision::FrameTruth t = truth_;
  // Two pieces of one line, split by an occluder.
  t.lines[0].a_m = {3, -1.5};
  t.lines[0].b_m = {3, -0.3};
  t.lines[2] = t.lines[0];
  t.lines[2].a_m = {3, 0.2};
  t.lines[2].b_m = {3, 1.5};
  t.lines[2].observable = true;
  // Bridges the gap: covers 1.2 m of piece 0 and 1.3 m of piece 2, both of the same painted line.
  vision::Detections d = WithLine({3, -1.5}, {3, 1.5});
  auto s = vision::ScoreFrame(t, d, mask_, marks_, options_).features[Feature::kFieldLines];
  EXPECT_EQ(s, Counts(3, 2, 0, 1, 1));
  // A piece of another line lying on the same stretch gets no credit from it.
  t.lines[0].name = "some other line";
  s = vision::ScoreFrame(t, d, mask_, marks_, options_).features[Feature::kFieldLines];
  EXPECT_EQ(s, Counts(3, 1, 0, 1, 1));
}

TEST_F(FrameScorerTest, LineOffEveryMarkingIsAFalsePositive) {
  EXPECT_EQ(Score(WithLine({1, 1}, {1, 2}), Feature::kFieldLines), Counts(2, 0, 1, 1, 1));
  // On a whole true line (the halfway line at x = -0.5), though not on an observable piece.
  EXPECT_EQ(Score(WithLine({-0.5, 1}, {-0.5, 2.5}), Feature::kFieldLines).false_positives, 0);
  // On the unobservable piece of the touch line right.
  EXPECT_EQ(Score(WithLine({1, -3}, {1.6, -3}), Feature::kFieldLines), Counts(2, 0, 0, 1, 1));
  // Running off the end of the goal area line (x = 3, y up to 2.5): y 2.0 .. 2.65 lies within 0.15 m.
  EXPECT_EQ(Score(WithLine({3, 2.0}, {3, 3.25}), Feature::kFieldLines).false_positives, 0);  // 0.65 of 1.25 m: 52 %
  EXPECT_EQ(Score(WithLine({3, 2.0}, {3, 3.35}), Feature::kFieldLines).false_positives, 1);  // 0.65 of 1.35 m: 48 %
}

TEST_F(FrameScorerTest, LineOnTheCentreCircleOrAMarkIsNotAFalsePositive) {
  const Vector2d c(-0.5, 0);
  auto on_circle = [&](double deg) -> Vector2d {
    return c + 0.75 * Vector2d(std::cos(deg * M_PI / 180), std::sin(deg * M_PI / 180));
  };
  EXPECT_EQ(Score(WithLine(on_circle(80), on_circle(100)), Feature::kFieldLines).false_positives, 0);
  // The same chord 0.3 m outside the circle.
  EXPECT_EQ(Score(WithLine(on_circle(80) + Vector2d(0, 0.3), on_circle(100) + Vector2d(0, 0.3)), Feature::kFieldLines)
                .false_positives,
            1);
  // The opponent penalty mark at (2.2, 0).
  EXPECT_EQ(Score(WithLine({2.1, 0}, {2.3, 0}), Feature::kFieldLines).false_positives, 0);
  EXPECT_EQ(Score(WithLine({2.1, 0.3}, {2.3, 0.3}), Feature::kFieldLines).false_positives, 1);
  // Without the robot pose the marks are unknown.
  EXPECT_EQ(vision::ScoreFrame(truth_, WithLine({2.1, 0}, {2.3, 0}), mask_, {}, options_)
                .features[Feature::kFieldLines]
                .false_positives,
            1);
}

TEST_F(FrameScorerTest, CircleCentreWithinToleranceAndFalsePositives) {
  vision::Detections d = Empty();
  d.centre_circle = vision::CircleDetection{};
  d.centre_circle->center_m = {-0.5 + 0.29, 0};
  EXPECT_EQ(Score(d, Feature::kCentreCircle), Counts(1, 1, 0, 1, 1));
  d.centre_circle->center_m = {-0.5, 0.31};
  EXPECT_EQ(Score(d, Feature::kCentreCircle), Counts(1, 0, 1, 1, 1));
  // Near an unobservable circle: neither; with no circle in the truth at all: a false positive.
  vision::FrameTruth t = truth_;
  t.centre_circle->observable = false;
  d.centre_circle->center_m = {-0.5, 0.1};
  EXPECT_EQ(vision::ScoreFrame(t, d, mask_, marks_, options_).features[Feature::kCentreCircle], Counts(0, 0, 0, 0, 1));
  t.centre_circle.reset();
  EXPECT_EQ(vision::ScoreFrame(t, d, mask_, marks_, options_).features[Feature::kCentreCircle], Counts(0, 0, 1, 0, 1));
}

TEST_F(FrameScorerTest, GoalPostBaseWithinToleranceAndFalsePositives) {
  vision::Detections d = Empty();
  d.goal_posts.push_back({{0, 0}, {0, 0}, {4 + 0.29, 1.3}, 1});
  EXPECT_EQ(Score(d, Feature::kGoalPosts), Counts(2, 1, 0, 1, 1));
  d.goal_posts[0].base_m = {4, -1.3 - 0.31};
  EXPECT_EQ(Score(d, Feature::kGoalPosts), Counts(2, 0, 1, 1, 1));
  d.goal_posts[0].base_m = {-5, 1.4};  // the unobservable own-goal post
  EXPECT_EQ(Score(d, Feature::kGoalPosts), Counts(2, 0, 0, 1, 1));
}

TEST_F(FrameScorerTest, RobotWithinToleranceAndFalsePositives) {
  vision::Detections d = Empty();
  vision::ObstacleDetection o;
  o.ego_m = {2, 0.8 + 0.34};
  d.obstacles.push_back(o);
  EXPECT_EQ(Score(d, Feature::kRobots), Counts(1, 1, 0, 1, 1));
  d.obstacles[0].ego_m = {2 + 0.36, 0.8};
  EXPECT_EQ(Score(d, Feature::kRobots), Counts(1, 0, 1, 1, 1));
  d.obstacles[0].ego_m = {1.5, -1.0};  // the robot with hidden feet
  EXPECT_EQ(Score(d, Feature::kRobots), Counts(1, 0, 0, 1, 1));
}

TEST_F(FrameScorerTest, StricterOptionsAreHonouredLooserAreRefused) {
  vision::EvaluationOptions strict;
  strict.robot_max_distance_m = 0.2;
  vision::Detections d = Empty();
  vision::ObstacleDetection o;
  o.ego_m = {2, 0.8 + 0.25};
  d.obstacles.push_back(o);
  EXPECT_EQ(vision::ScoreFrame(truth_, d, mask_, marks_, strict).features[Feature::kRobots].found, 0);
  EXPECT_EQ(Score(d, Feature::kRobots).found, 1);

  std::string why;
  EXPECT_TRUE(vision::EvaluationOptions{}.Check(&why)) << why;
  vision::EvaluationOptions loose;
  loose.robot_max_distance_m = 0.5;
  EXPECT_FALSE(loose.Check(&why));
  EXPECT_NE(why.find("robot_max_distance_m"), std::string::npos) << why;
  loose = {};
  loose.boundary_min_iou = 0.8;
  EXPECT_FALSE(loose.Check(&why));
  EXPECT_NE(why.find("boundary_min_iou"), std::string::npos) << why;
  loose = {};
  loose.line_max_angle_deg = 15;
  EXPECT_FALSE(loose.Check(&why));
  loose = {};
  loose.line_min_coverage = 0.4;
  EXPECT_FALSE(loose.Check(&why));
  EXPECT_THROW(vision::ScoreFrame(truth_, d, mask_, marks_, loose), vision::ContractError);
}

TEST_F(FrameScorerTest, MarksInEgoFollowThePose) {
  const auto marks = vision::MarksInEgo(vision::FieldDimensions{}, {1.0, 2.0, M_PI / 2});
  // The centre mark (field origin) seen from (1, 2) facing +y: ego = R(-90 deg) * (-1, -2) = (-2, 1).
  Vector2d mid = Vector2d::Zero();
  for (size_t i = 2; i < 4; ++i) mid += 0.25 * (marks[i].a + marks[i].b);
  EXPECT_NEAR(mid.x(), -2.0, 1e-12);
  EXPECT_NEAR(mid.y(), 1.0, 1e-12);
}

}  // namespace
}  // namespace sv
