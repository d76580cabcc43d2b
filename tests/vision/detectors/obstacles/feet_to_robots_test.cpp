// The obstacle detector's last stage on hand-made feet: the stacked-torso rule (DropStackedFeet)
// and the grouping into robots with their probabilities (FeetToRobots), each number worked out by
// hand below.
#include "vision/detectors/obstacles/feet_to_robots.h"

#include <gtest/gtest.h>

namespace sv::vision::obstacles {
namespace {

Foot MakeFoot(cv::Rect box, Eigen::Vector2d ground, int area = 100) {
  return Foot{Eigen::Vector2d(box.x + box.width / 2.0, box.y + box.height - 1), ground, box, area, false};
}

// A robot 1 m ahead: its feet at rows 300..309; its dark torso at rows 270..297 just above them
// (bottom 298, a 2 px gap <= max(6, 28 / 2)), over the same columns (98..121 covers the feet's
// 100..119: overlap 20 > 0.3 * 20). The torso's lowest point, put on the ground, lies behind the
// robot (1.6 m).
const Foot kFeet = MakeFoot({100, 300, 20, 10}, {1.0, 0.0});
const Foot kTorso = MakeFoot({98, 270, 24, 28}, {1.6, 0.0});

TEST(StackedFeetTest, TheTorsoAboveTheFeetThatProjectsFartherIsDropped) {
  std::vector<ObstacleResult::Rejection> rejected;
  const std::vector<Foot> kept = DropStackedFeet({kTorso, kFeet}, {}, true, rejected);
  ASSERT_EQ(kept.size(), 1u);
  EXPECT_EQ(kept[0].box, kFeet.box);
  ASSERT_EQ(rejected.size(), 1u);
  EXPECT_EQ(rejected[0].box_px, kTorso.box);
}

TEST(StackedFeetTest, WithAPoseOnlyAPartFartherOnTheGroundThanThePartBelowIsDropped) {
  // The same boxes, but the upper part nearer on the ground than the lower one (0.8 m against
  // 1.0 m): not the robot's own torso seen against the far field, so both stay.
  Foot nearer = kTorso;
  nearer.ground = {0.8, 0.0};
  std::vector<ObstacleResult::Rejection> rejected;
  EXPECT_EQ(DropStackedFeet({nearer, kFeet}, {}, true, rejected).size(), 2u);
  EXPECT_TRUE(rejected.empty());
  // Without a pose the ground is not known: the image geometry alone drops it.
  EXPECT_EQ(DropStackedFeet({nearer, kFeet}, {}, false, rejected).size(), 1u);
  EXPECT_EQ(rejected.size(), 1u);
}

TEST(StackedFeetTest, OnlyAPartJustAboveAndOverTheSameColumnsIsDropped) {
  std::vector<ObstacleResult::Rejection> rejected;
  // Beside the feet (columns 130..153, no overlap with 100..119): kept.
  Foot beside = kTorso;
  beside.box.x = 130;
  EXPECT_EQ(DropStackedFeet({beside, kFeet}, {}, true, rejected).size(), 2u);
  // Overlapping 6 columns of the narrower's 20 (0.3 * 20 = 6 is not more): kept; 7 columns: dropped.
  Foot edge = kTorso;
  edge.box.x = 82;  // columns 82..105: overlap 100..105, 6 px
  EXPECT_EQ(DropStackedFeet({edge, kFeet}, {}, true, rejected).size(), 2u);
  edge.box.x = 83;  // 83..106: overlap 7 px
  EXPECT_EQ(DropStackedFeet({edge, kFeet}, {}, true, rejected).size(), 1u);
  rejected.clear();
  // Too far above: the gap is 15 px > max(6, 28 / 2) = 14: kept; 14 px: dropped.
  Foot high = kTorso;
  high.box.y = 300 - 15 - 28;
  EXPECT_EQ(DropStackedFeet({high, kFeet}, {}, true, rejected).size(), 2u);
  high.box.y += 1;
  EXPECT_EQ(DropStackedFeet({high, kFeet}, {}, true, rejected).size(), 1u);
  // The part below must reach lower than the upper one: two side-by-side feet of one height stay.
  rejected.clear();
  const Foot twin = MakeFoot({110, 300, 20, 10}, {1.05, 0.1});
  EXPECT_EQ(DropStackedFeet({twin, kFeet}, {}, true, rejected).size(), 2u);
  EXPECT_TRUE(rejected.empty());
}

// A close dark robot joined to its feet in one component wider than feet (rejected as such) with
// its arm, cut off from the body by the field boundary, hanging in front of the field: the arm's
// lowest point (row 145) put on the ground lies 0.7 m behind the robot. The body's component
// (columns 110..320, rows 55..290) reaches lower and covers the arm's columns (100..149).
TEST(StackedFeetTest, APartAboveABodyWiderThanFeetIsDroppedOnlyWhenThatBodyIsGiven) {
  const Foot arm = MakeFoot({100, 60, 50, 86}, {1.45, -0.3});
  const Foot body = MakeFoot({110, 55, 210, 236}, {0.75, -0.3});
  std::vector<ObstacleResult::Rejection> rejected;
  EXPECT_EQ(DropStackedFeet({arm}, {}, true, rejected).size(), 1u) << "without the body the arm is a robot";
  EXPECT_TRUE(rejected.empty());
  EXPECT_TRUE(DropStackedFeet({arm}, {body}, true, rejected).empty());
  ASSERT_EQ(rejected.size(), 1u);
  EXPECT_EQ(rejected[0].box_px, arm.box);
  // A body farther on the ground than the part above it is another robot behind: the part stays.
  Foot far_body = body;
  far_body.ground = {2.0, -0.3};
  rejected.clear();
  EXPECT_EQ(DropStackedFeet({arm}, {far_body}, true, rejected).size(), 1u);
  // Feet lower than the body's bottom row stay.
  EXPECT_EQ(DropStackedFeet({kFeet}, {body}, true, rejected).size(), 1u);
}

TEST(FeetToRobotsTest, TheProbabilityIsTheBlackAreaOverFourTimesTheMinimum) {
  ObstacleOptions o;
  o.candidates.min_area_px = 100;  // saturates at 400 px
  o.grouping.cluster_distance_m = 0.3;
  o.grouping.touching_feet_px = 2;
  std::vector<ObstacleResult::Rejection> rejected;
  // Robot A: two feet 0.14 m apart on the ground (one robot), 60 + 80 px: 140 / 400 = 0.35.
  // Robot B: one foot of 100 px, far from A on the ground and in the image: 100 / 400 = 0.25.
  // Robot C: one foot of 900 px: 900 / 400, saturated at 1.
  const std::vector<Foot> feet = {
      MakeFoot({100, 300, 10, 8}, {1.0, 0.07}, 60), MakeFoot({115, 300, 10, 8}, {1.0, -0.07}, 80),
      MakeFoot({300, 250, 10, 8}, {2.0, -1.0}, 100), MakeFoot({500, 350, 30, 30}, {0.8, -1.5}, 900)};
  const std::vector<ObstacleDetection> robots = FeetToRobots(feet, true, o, rejected);
  ASSERT_EQ(robots.size(), 3u);
  EXPECT_DOUBLE_EQ(robots[0].probability, 0.35);
  EXPECT_DOUBLE_EQ(robots[1].probability, 0.25);
  EXPECT_DOUBLE_EQ(robots[2].probability, 1.0);
  // A robot stands at its feet's mean; its box holds them all.
  EXPECT_NEAR((robots[0].ego_m - Eigen::Vector2d(1.0, 0.0)).norm(), 0.0, 1e-12);
  EXPECT_EQ(robots[0].box_px, Eigen::Vector4d(100, 300, 25, 8));
  EXPECT_TRUE(rejected.empty());
}

TEST(FeetToRobotsTest, ADarkBodyJoinedByItsBoxStandsWhereItsNearestFeetStand) {
  // Two feet 1.0 m ahead (0.14 m apart), and the robot's dark arm hanging beside them, its box
  // touching the first's (columns 91..98 and rows 200..299 against 100..109 and 300..307: within
  // 2 px), its lowest point on the ground 2.2 m away (seen against the far field). All three are
  // one robot.
  ObstacleOptions o;
  const std::vector<Foot> feet = {MakeFoot({100, 300, 10, 8}, {1.0, 0.07}), MakeFoot({115, 300, 10, 8}, {1.0, -0.07}),
                                  MakeFoot({91, 200, 8, 100}, {2.2, 0.1})};
  std::vector<ObstacleResult::Rejection> rejected;
  std::vector<ObstacleDetection> robots = FeetToRobots(feet, true, o, rejected);
  ASSERT_EQ(robots.size(), 1u);
  // Only the feet within cluster_distance_m (0.3) of the nearest one (1.0 m) place it...
  EXPECT_NEAR((robots[0].ego_m - Eigen::Vector2d(1.0, 0.0)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((robots[0].foot_px - Eigen::Vector2d(112.5, 307)).norm(), 0.0, 1e-12);
  // ...its box holds all three.
  EXPECT_EQ(robots[0].box_px, Eigen::Vector4d(91, 200, 34, 108));
  // Off (all parts' mean): 1.4 m away, 0.4 m behind its feet.
  o.grouping.position_from_nearest_feet = false;
  robots = FeetToRobots(feet, true, o, rejected);
  ASSERT_EQ(robots.size(), 1u);
  EXPECT_NEAR(robots[0].ego_m.x(), 1.4, 1e-12);
}

TEST(FeetToRobotsTest, ALonePostLikeFootIsAPostAndTwoPostLikeLegsAreARobot) {
  ObstacleOptions o;
  std::vector<ObstacleResult::Rejection> rejected;
  Foot post = MakeFoot({200, 100, 8, 200}, {3.0, 1.0});
  post.post_like = true;
  EXPECT_TRUE(FeetToRobots({post}, true, o, rejected).empty());
  ASSERT_EQ(rejected.size(), 1u);
  Foot other_leg = MakeFoot({212, 100, 8, 200}, {3.0, 1.15});
  other_leg.post_like = true;
  EXPECT_EQ(FeetToRobots({post, other_leg}, true, o, rejected).size(), 1u);
}

}  // namespace
}  // namespace sv::vision::obstacles
