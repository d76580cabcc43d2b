#include "vision/detectors/obstacle_detector.h"

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include "tests/support/raycast_scene.h"
#include "vision/geometry/kinematics.h"
#include "vision/pipeline/pipeline.h"

namespace sv::vision {
namespace {

// The robot 2 m ahead in the scenes below: lit black feet, grey legs, a torso.
std::vector<test::SceneBox> RobotTwoMetresAhead() {
  return {
      {{1.95, 0.20, 0.0}, {2.09, 0.28, 0.05}, {40, 40, 40}},     // left foot (lit black)
      {{1.95, 0.32, 0.0}, {2.09, 0.40, 0.05}, {40, 40, 40}},     // right foot
      {{1.99, 0.21, 0.05}, {2.06, 0.27, 0.50}, {170, 170, 170}},  // left leg
      {{1.99, 0.33, 0.05}, {2.06, 0.39, 0.50}, {170, 170, 170}},  // right leg
      {{2.00, 0.24, 0.50}, {2.08, 0.36, 0.85}, {190, 190, 190}},  // torso
  };
}

// Lit green grass, 12 x 8 m.
std::optional<cv::Vec3b> PlainField(const Eigen::Vector2d& g) {
  if (std::abs(g.x()) >= 6 || std::abs(g.y()) >= 4) return std::nullopt;
  return cv::Vec3b(40, 140, 50);
}

// The obstacle detector on a ray-cast scene whose field is where `ground` has a colour.
ObstacleResult DetectIn(const cv::Mat& bgr, const Projection& proj, const test::GroundColour& ground, const ObstacleOptions& o) {
  test::SceneFrame scene(bgr, proj);
  scene.ctx().field_mask = test::GroundMask(proj, bgr.size(), ground);
  return DetectObstacles(scene.ctx(), o);
}

// The hall around the field: lit (lamps or daylight), or dark (only a spot on the field, which
// makes cast shadows pitch black; ObstacleOptions::dark_hall_share).
const cv::Vec3b kLitHall(110, 110, 110), kDarkHall(4, 4, 4);

// A hand-made scene seen from the default robot looking down at the field: lit green grass, a
// robot 2 m ahead (black feet, grey legs above them) and a flat black patch on the grass to its
// right with nothing standing on it: lit black (a ball's dark patch) or pitch dark (a cast shadow).
class ObstacleDetectorTest : public ::testing::Test {
 protected:
  explicit ObstacleDetectorTest(uint8_t patch_value = 35, cv::Vec3b hall = kLitHall, uint8_t feet_value = 40)
      : proj_(Camera(DefaultWideAngleCamera()), test::HeadPose(0.6)) {
    ground_ = [patch_value](const Eigen::Vector2d& g) -> std::optional<cv::Vec3b> {
      if (std::abs(g.x()) >= 6 || std::abs(g.y()) >= 4) return std::nullopt;
      const bool patch = g.x() > 1.9 && g.x() < 2.05 && g.y() > -0.45 && g.y() < -0.3;
      return patch ? cv::Vec3b(patch_value, patch_value, patch_value) : cv::Vec3b(40, 140, 50);
    };
    std::vector<test::SceneBox> robot = RobotTwoMetresAhead();
    robot[0].bgr = robot[1].bgr = cv::Vec3b(feet_value, feet_value, feet_value);
    bgr_ = test::RayCastScene(proj_, {640, 480}, robot, ground_, hall);
  }

  ObstacleResult Detect(const ObstacleOptions& o) const { return DetectIn(bgr_, proj_, ground_, o); }

  Projection proj_;
  test::GroundColour ground_;
  cv::Mat bgr_;
};

TEST_F(ObstacleDetectorTest, FindsTheRobotAtItsFeetAndRejectsTheFlatPatch) {
  const ObstacleResult r = Detect(ObstacleOptions{});
  ASSERT_EQ(r.obstacles.size(), 1u);
  // The feet's front edge (x = 1.95) is the lowest point in the image; between the feet, y ~ 0.3.
  EXPECT_NEAR(r.obstacles[0].ego_m.x(), 1.95, 0.1);
  EXPECT_NEAR(r.obstacles[0].ego_m.y(), 0.30, 0.1);
  const bool patch_rejected = std::any_of(r.rejected.begin(), r.rejected.end(), [](const ObstacleResult::Rejection& j) {
    return j.reason.find("nothing stands on it") != std::string::npos;
  });
  EXPECT_TRUE(patch_rejected);
}

TEST_F(ObstacleDetectorTest, WithoutTheStandingCheckThePatchIsAnObstacle) {
  ObstacleOptions o;
  o.ground_rules.min_standing_fraction = 0;
  const ObstacleResult r = Detect(o);
  ASSERT_EQ(r.obstacles.size(), 2u);
  const bool patch = std::any_of(r.obstacles.begin(), r.obstacles.end(),
                                 [](const ObstacleDetection& d) { return std::abs(d.ego_m.y() + 0.37) < 0.1; });
  EXPECT_TRUE(patch);
}

TEST_F(ObstacleDetectorTest, WhatTheBodyMaskCoversIsNeverAnObstacle) {
  // The default own-body box (around the robot's own feet) leaves the robot 2 m ahead alone; a box
  // moved over that robot masks it out.
  ObstacleOptions o;
  o.body.min_m = {1.8, 0.1, 0.0};
  o.body.max_m = {2.2, 0.5, 0.9};
  const ObstacleResult r = Detect(o);
  EXPECT_TRUE(r.obstacles.empty());
}

TEST_F(ObstacleDetectorTest, OnlyWithinTheDistanceInterval) {
  // The paper's "predefined distance interval": the robot 2 m ahead is outside [0.2, 1.5] and
  // [2.5, 7] m, inside the default [0.2, 7].
  auto outside = [](const ObstacleResult& r) {
    return r.obstacles.empty() && std::any_of(r.rejected.begin(), r.rejected.end(), [](const ObstacleResult::Rejection& j) {
             return j.reason == "outside the distance interval";
           });
  };
  ObstacleOptions near_only;
  near_only.ground_rules.max_distance_m = 1.5;
  EXPECT_TRUE(outside(Detect(near_only)));
  ObstacleOptions far_only;
  far_only.ground_rules.min_distance_m = 2.5;
  EXPECT_TRUE(outside(Detect(far_only)));
  ObstacleOptions defaults;
  defaults.ground_rules.min_standing_fraction = 0;  // the flat patch counts too: two obstacles, both inside
  EXPECT_EQ(Detect(defaults).obstacles.size(), 2u);
}

bool RejectedAsShadow(const ObstacleResult& r) {
  return std::any_of(r.rejected.begin(), r.rejected.end(),
                     [](const ObstacleResult::Rejection& j) { return j.reason.find("a shadow") == 0; });
}

class ShadowPatchTest : public ObstacleDetectorTest {
 protected:
  ShadowPatchTest() : ObstacleDetectorTest(8, kDarkHall) {}
};

TEST_F(ShadowPatchTest, APitchDarkPatchIsAShadowNotAFoot) {
  // Even without the standing check, a patch far darker than lit black is not an obstacle in a
  // dark hall.
  ObstacleOptions o;
  o.ground_rules.min_standing_fraction = 0;
  const ObstacleResult r = Detect(o);
  EXPECT_TRUE(r.dark_hall);
  EXPECT_GT(r.unlit_share, o.image_rules.dark_hall_share);
  ASSERT_EQ(r.obstacles.size(), 1u);
  EXPECT_NEAR(r.obstacles[0].ego_m.y(), 0.30, 0.1);
  EXPECT_TRUE(RejectedAsShadow(r));
  // With the shadow rule off too, the patch counts.
  o.image_rules.shadow_ratio = 0;
  EXPECT_EQ(Detect(o).obstacles.size(), 2u);
}

// Daylight or lamps: the robot's black feet in their own shade are as dark as a spot's shadow
// (V 8 on grass of V 140, under shadow_ratio 0.2 of it), and a shadow on the grass would be a
// darker green, not black.
class FeetInTheirShadeTest : public ObstacleDetectorTest {
 protected:
  explicit FeetInTheirShadeTest(cv::Vec3b hall = kLitHall) : ObstacleDetectorTest(35, hall, 8) {}
};
class FeetInTheirShadeInADarkHallTest : public FeetInTheirShadeTest {
 protected:
  FeetInTheirShadeInADarkHallTest() : FeetInTheirShadeTest(kDarkHall) {}
};

TEST_F(FeetInTheirShadeTest, InALitHallTheyAreFeet) {
  const ObstacleResult r = Detect(ObstacleOptions{});
  EXPECT_FALSE(r.dark_hall);
  EXPECT_LT(r.unlit_share, ObstacleOptions{}.image_rules.dark_hall_share);
  ASSERT_EQ(r.obstacles.size(), 1u);
  EXPECT_NEAR(r.obstacles[0].ego_m.x(), 1.95, 0.1);
  EXPECT_NEAR(r.obstacles[0].ego_m.y(), 0.30, 0.1);
  // With the shadow rules applied in every light, they are taken for a shadow.
  ObstacleOptions always;
  always.image_rules.dark_hall_share = 0;
  const ObstacleResult r_always = Detect(always);
  EXPECT_TRUE(r_always.obstacles.empty());
  EXPECT_TRUE(RejectedAsShadow(r_always));
}

TEST_F(FeetInTheirShadeInADarkHallTest, InADarkHallTheyCountAsAShadow) {
  // Under one spot nothing that dark is lit: the rule's trade-off, stated.
  const ObstacleResult r = Detect(ObstacleOptions{});
  EXPECT_TRUE(r.dark_hall);
  EXPECT_TRUE(r.obstacles.empty());
  EXPECT_TRUE(RejectedAsShadow(r));
}

// The robot of ObstacleDetectorTest (black feet, grey legs) and, on its left, a white ball at the
// field's edge with the wall right behind it; the ball's lit black shadow lies on the grass in
// front of it. Above the ball the standing check sees the wall, not grass: only the ball rule
// tells its shadow from a foot. A second variant joins a pitch-dark shadow to the robot's feet,
// reaching towards the camera, and blurs the image (a real lens's edge spread): the shadow's rim is
// then as bright as a lit foot.
class BallAndShadowTest : public ::testing::Test {
 protected:
  BallAndShadowTest() : proj_(Camera(DefaultWideAngleCamera()), test::HeadPose(0.6)) {}

  // The robot's feet at x 1.95..2.09; with `shadow`, a pitch-dark shadow from x 1.6 up to them.
  // A pitch-dark shadow needs a dark hall (no light fills it in), so the hall is dark with either.
  void Render(bool ball, bool shadow, bool dark_patch = false) {
    std::vector<test::SceneBox> boxes = RobotTwoMetresAhead();
    if (ball) boxes.push_back({{2.0, -0.7, 0.0}, {2.2, -0.5, 0.2}, {225, 225, 225}});
    ground_ = [ball, shadow, dark_patch](const Eigen::Vector2d& g) -> std::optional<cv::Vec3b> {
      if (std::abs(g.x()) >= 6 || std::abs(g.y()) >= 4) return std::nullopt;
      if (ball && g.y() < -0.4 && g.x() > 2.25) return std::nullopt;  // the field ends behind the ball
      if (ball && g.x() > 1.85 && g.x() < 2.1 && g.y() > -0.72 && g.y() < -0.48) return cv::Vec3b(35, 35, 35);
      if (shadow && g.x() > 1.6 && g.x() < 2.0 && g.y() > 0.18 && g.y() < 0.42) return cv::Vec3b(5, 5, 5);
      if (dark_patch && g.x() > 1.7 && g.x() < 2.1 && g.y() > -0.75 && g.y() < -0.35) return cv::Vec3b(5, 5, 5);
      return cv::Vec3b(40, 140, 50);
    };
    bgr_ = test::RayCastScene(proj_, {640, 480}, boxes, ground_, shadow || dark_patch ? kDarkHall : kLitHall);
    if (shadow || dark_patch) cv::GaussianBlur(bgr_, bgr_, {5, 5}, 1.0);
  }

  ObstacleResult Detect(const ObstacleOptions& o) const { return DetectIn(bgr_, proj_, ground_, o); }

  static bool HasRejection(const ObstacleResult& r, const std::string& reason) {
    return std::any_of(r.rejected.begin(), r.rejected.end(),
                       [&](const ObstacleResult::Rejection& j) { return j.reason.find(reason) == 0; });
  }

  Projection proj_;
  cv::Mat bgr_;
  test::GroundColour ground_;
};

TEST_F(BallAndShadowTest, ABallsShadowAtTheFieldEdgeIsNotARobot) {
  Render(/*ball=*/true, /*shadow=*/false);
  const ObstacleResult r = Detect(ObstacleOptions{});
  ASSERT_EQ(r.obstacles.size(), 1u);  // the robot, whose grey legs go on up past the ball's height
  EXPECT_NEAR(r.obstacles[0].ego_m.y(), 0.30, 0.1);
  EXPECT_TRUE(HasRejection(r, "a ball stands on it"));
  // Without the ball rule the shadow passes every other check (the wall behind the ball looks
  // like a body standing there).
  ObstacleOptions off;
  off.ground_rules.ball_diameter_m = 0;
  const ObstacleResult r_off = Detect(off);
  ASSERT_EQ(r_off.obstacles.size(), 2u);
  EXPECT_TRUE(std::any_of(r_off.obstacles.begin(), r_off.obstacles.end(),
                          [](const ObstacleDetection& d) { return std::abs(d.ego_m.y() + 0.6) < 0.15; }));
}

TEST_F(BallAndShadowTest, AShadowJoinedToTheFeetDoesNotMoveTheirGroundPoint) {
  Render(/*ball=*/false, /*shadow=*/true);
  const ObstacleResult r = Detect(ObstacleOptions{});
  ASSERT_EQ(r.obstacles.size(), 1u);
  EXPECT_NEAR(r.obstacles[0].ego_m.x(), 1.95, 0.1);  // the feet's front edge, not the shadow's tip
  EXPECT_NEAR(r.obstacles[0].ego_m.y(), 0.30, 0.1);
  // Without the solid part the blurred rim at the shadow's tip becomes the "foot".
  ObstacleOptions off;
  off.image_rules.solid_ratio = 0;
  const ObstacleResult r_off = Detect(off);
  ASSERT_EQ(r_off.obstacles.size(), 1u);
  EXPECT_LT(r_off.obstacles[0].ego_m.x(), 1.8);
}

TEST_F(BallAndShadowTest, AShadowWhoseOnlyBrightPixelsAreItsRimIsNotAFoot) {
  // A pitch-dark patch with nothing on it, blurred: its rim is as bright as lit black, so it is
  // not "made only of shadow pixels", but nothing of it survives the 3x3 opening.
  Render(/*ball=*/false, /*shadow=*/false, /*dark_patch=*/true);
  ObstacleOptions o;
  o.ground_rules.min_standing_fraction = 0;  // the rule under test alone
  const ObstacleResult r = Detect(o);
  ASSERT_EQ(r.obstacles.size(), 1u);
  EXPECT_NEAR(r.obstacles[0].ego_m.y(), 0.30, 0.1);
  EXPECT_TRUE(HasRejection(r, "a shadow (only its rim"));
  o.image_rules.solid_ratio = 0;
  EXPECT_EQ(Detect(o).obstacles.size(), 2u);
}

// The robot 2 m ahead and a white ball 1.5 m ahead with dark patches on the face the camera
// sees: one on its lower left rim (grass beside and under it) and one across its middle right
// above the first, so the column over the rim patch is dark at the ball's half height and BallOn
// does not see the ball there. (The standing check is off: nothing stands on the patch, and the
// rule under test is to reject it on its own.)
TEST(BallPatches, ADarkPatchOnABallsRimIsNotARobot) {
  const Projection proj(Camera(DefaultWideAngleCamera()), test::HeadPose(0.6));
  std::vector<test::SceneBox> boxes = RobotTwoMetresAhead();
  boxes.push_back({{1.50, -0.30, 0.0}, {1.70, -0.10, 0.2}, {225, 225, 225}});  // the ball
  boxes.push_back({{1.49, -0.16, 0.01}, {1.50, -0.10, 0.07}, {35, 35, 35}});   // rim patch (left is +y)
  boxes.push_back({{1.49, -0.24, 0.08}, {1.50, -0.12, 0.15}, {35, 35, 35}});   // middle patch
  const test::GroundColour ground = PlainField;
  const cv::Mat bgr = test::RayCastScene(proj, {640, 480}, boxes, ground, {110, 110, 110});
  ObstacleOptions o;
  o.ground_rules.min_standing_fraction = 0;
  const ObstacleResult r = DetectIn(bgr, proj, ground, o);
  ASSERT_EQ(r.obstacles.size(), 1u);  // the robot: its white legs reach far above a ball's height
  EXPECT_NEAR(r.obstacles[0].ego_m.y(), 0.30, 0.1);
  EXPECT_TRUE(std::any_of(r.rejected.begin(), r.rejected.end(),
                          [](const ObstacleResult::Rejection& j) { return j.reason == "a dark patch of a ball"; }));
  // Without the ball rules the rim patch is a robot at the ball.
  o.ground_rules.ball_diameter_m = 0;
  const ObstacleResult r_off = DetectIn(bgr, proj, ground, o);
  ASSERT_EQ(r_off.obstacles.size(), 2u);
  EXPECT_TRUE(std::any_of(r_off.obstacles.begin(), r_off.obstacles.end(),
                          [](const ObstacleDetection& d) { return std::abs(d.ego_m.y() + 0.13) < 0.1 && d.ego_m.x() < 1.8; }));
}

// The same ball lit from one side, alone on darker grass (V 90): the half with the rim patch in
// shade, grey (V 130: below the white range, unsaturated, brighter than the grass), so the white
// range holds only the far half. The grey is the ball too, and the rim patch is one of its patches.
TEST(BallPatches, APatchOnTheShadedSideOfABallIsNotARobot) {
  const Projection proj(Camera(DefaultWideAngleCamera()), test::HeadPose(0.6));
  const std::vector<test::SceneBox> boxes = {
      {{1.50, -0.30, 0.0}, {1.70, -0.20, 0.2}, {225, 225, 225}},  // the lit half
      {{1.50, -0.20, 0.0}, {1.70, -0.10, 0.2}, {130, 130, 130}},  // the shaded half
      {{1.49, -0.16, 0.01}, {1.50, -0.10, 0.07}, {20, 20, 20}},   // rim patch
      {{1.49, -0.24, 0.08}, {1.50, -0.12, 0.15}, {20, 20, 20}},   // middle patch
  };
  const test::GroundColour ground = [](const Eigen::Vector2d& g) -> std::optional<cv::Vec3b> {
    if (std::abs(g.x()) >= 6 || std::abs(g.y()) >= 4) return std::nullopt;
    return cv::Vec3b(25, 90, 30);
  };
  const cv::Mat bgr = test::RayCastScene(proj, {640, 480}, boxes, ground, {110, 110, 110});
  ObstacleOptions o;
  o.ground_rules.min_standing_fraction = 0;  // the rule under test alone
  const ObstacleResult r = DetectIn(bgr, proj, ground, o);
  EXPECT_TRUE(r.obstacles.empty());
  EXPECT_TRUE(std::any_of(r.rejected.begin(), r.rejected.end(),
                          [](const ObstacleResult::Rejection& j) { return j.reason == "a dark patch of a ball"; }));
  // Without the ball rules the rim patch is a robot at the ball.
  o.ground_rules.ball_diameter_m = 0;
  const ObstacleResult r_off = DetectIn(bgr, proj, ground, o);
  EXPECT_TRUE(std::any_of(r_off.obstacles.begin(), r_off.obstacles.end(),
                          [](const ObstacleDetection& d) { return std::abs(d.ego_m.y() + 0.13) < 0.1 && d.ego_m.x() < 1.8; }));
}

// A ball close in front of the robot, seen steeply from above (its silhouette is taller in the
// image than its vertical diameter), with two such patches, and a thin white pole just behind it
// whose image joins the ball's white to the top of the image (a goal net's mesh does that): the
// white is opened before its shape is judged.
TEST(BallPatches, APatchOfANearBallInFrontOfThinWhiteIsNotARobot) {
  const Projection proj(Camera(DefaultWideAngleCamera()), test::HeadPose(0.6));
  const std::vector<test::SceneBox> boxes = {
      {{0.60, -0.10, 0.0}, {0.80, 0.10, 0.2}, {225, 225, 225}},   // the ball
      {{0.59, 0.05, 0.0}, {0.60, 0.10, 0.05}, {35, 35, 35}},      // rim patch
      {{0.59, -0.04, 0.09}, {0.60, 0.08, 0.15}, {35, 35, 35}},    // middle patch
      {{1.00, 0.00, 0.0}, {1.004, 0.004, 2.5}, {235, 235, 235}},  // the pole
  };
  const test::GroundColour ground = PlainField;
  const cv::Mat bgr = test::RayCastScene(proj, {640, 480}, boxes, ground, {110, 110, 110});
  ObstacleOptions o;
  o.ground_rules.min_standing_fraction = 0;
  const ObstacleResult r = DetectIn(bgr, proj, ground, o);
  EXPECT_TRUE(r.obstacles.empty());
  EXPECT_TRUE(std::any_of(r.rejected.begin(), r.rejected.end(),
                          [](const ObstacleResult::Rejection& j) { return j.reason == "a dark patch of a ball"; }));
  o.ground_rules.ball_diameter_m = 0;
  EXPECT_EQ(DetectIn(bgr, proj, ground, o).obstacles.size(), 1u);
}

// A ball the ball stage found, 1.5 m ahead, with a dark patch low on the face the camera sees
// joined to its dark shadow on the grass in front of it: the component's box starts inside the
// ball's circle but its centre lies below it. (The other ball rules are off: the rule under test
// alone.)
TEST(BallPatches, APatchJoinedToTheBallsShadowIsNotARobot) {
  const Projection proj(Camera(DefaultWideAngleCamera()), test::HeadPose(0.6));
  const std::vector<test::SceneBox> boxes = {
      {{1.50, -0.30, 0.0}, {1.70, -0.10, 0.2}, {225, 225, 225}},  // the ball
      {{1.49, -0.25, 0.0}, {1.50, -0.15, 0.08}, {35, 35, 35}},    // its low patch
  };
  const test::GroundColour ground = [](const Eigen::Vector2d& g) -> std::optional<cv::Vec3b> {
    if (std::abs(g.x()) >= 6 || std::abs(g.y()) >= 4) return std::nullopt;
    if (g.x() > 1.38 && g.x() < 1.5 && g.y() > -0.27 && g.y() < -0.13) return cv::Vec3b(35, 35, 35);  // the shadow
    return cv::Vec3b(40, 140, 50);
  };
  const cv::Mat bgr = test::RayCastScene(proj, {640, 480}, boxes, ground, {110, 110, 110});
  const auto centre = proj.EgoToPixel({1.6, -0.2, 0.1}), left = proj.EgoToPixel({1.5, -0.1, 0.1}), right = proj.EgoToPixel({1.5, -0.3, 0.1});
  ASSERT_TRUE(centre && left && right);
  BallDetection ball;
  ball.center_px = *centre;
  ball.radius_px = 0.5 * (*left - *right).norm();
  auto detect = [&](const ObstacleOptions& o) {
    test::SceneFrame scene(bgr, proj);
    scene.ctx().field_mask = test::GroundMask(proj, bgr.size(), ground);
    scene.ctx().balls = {ball};
    return DetectObstacles(scene.ctx(), o);
  };
  ObstacleOptions o;
  o.ground_rules.min_standing_fraction = 0;
  o.ground_rules.ball_diameter_m = 0;
  const ObstacleResult r = detect(o);
  EXPECT_TRUE(r.obstacles.empty());
  EXPECT_TRUE(std::any_of(r.rejected.begin(), r.rejected.end(),
                          [](const ObstacleResult::Rejection& j) { return j.reason == "a patch of a ball the ball stage found"; }));
  // Only the box's centre inside the circle counted before: the patch and its shadow were a robot.
  o.image_rules.ball_shadow_reach = 0;
  const ObstacleResult r_off = detect(o);
  ASSERT_EQ(r_off.obstacles.size(), 1u);
  EXPECT_NEAR(r_off.obstacles[0].ego_m.x(), 1.38, 0.08);
}

// A far robot in mid-stride, one foot 0.3 m ahead of the other: on the ground the two feet are
// further apart than cluster_distance_m, in the image their components touch.
TEST(ObstacleClustering, FarFeetThatTouchInTheImageAreOneRobot) {
  const Projection proj(Camera(DefaultWideAngleCamera()), test::HeadPose(0.3));
  const std::vector<test::SceneBox> boxes = {
      {{3.30, 0.00, 0.0}, {3.44, 0.08, 0.05}, {40, 40, 40}},      // rear foot
      {{3.66, 0.06, 0.0}, {3.80, 0.14, 0.05}, {40, 40, 40}},      // front foot, 0.36 m ahead
      {{3.34, 0.01, 0.05}, {3.41, 0.07, 0.50}, {170, 170, 170}},  // legs
      {{3.70, 0.07, 0.05}, {3.77, 0.13, 0.50}, {170, 170, 170}},
      {{3.45, 0.02, 0.50}, {3.65, 0.15, 0.85}, {190, 190, 190}},  // torso
  };
  const test::GroundColour ground = PlainField;
  const cv::Mat bgr = test::RayCastScene(proj, {640, 480}, boxes, ground, {110, 110, 110});
  auto detect = [&](const ObstacleOptions& o) { return DetectIn(bgr, proj, ground, o); };
  ObstacleOptions apart;
  apart.grouping.touching_feet_px = -1;
  ASSERT_EQ(detect(apart).obstacles.size(), 2u) << "the scene does not separate the feet on the ground";
  const ObstacleResult one = detect(ObstacleOptions{});
  ASSERT_EQ(one.obstacles.size(), 1u);
  EXPECT_NEAR(one.obstacles[0].ego_m.x(), 3.5, 0.25);
}


// A black strip 1.2 m wide on the grass 2 m ahead (a bench's shadow, the dark edge of a mat), with
// the robot of the tests above beside it: wider on the ground than a robot's feet.
TEST(ObstacleWidth, AStripWiderThanARobotsFeetIsNoRobot) {
  const Projection proj(Camera(DefaultWideAngleCamera()), test::HeadPose(0.6));
  const test::GroundColour ground = [](const Eigen::Vector2d& g) -> std::optional<cv::Vec3b> {
    if (std::abs(g.x()) >= 6 || std::abs(g.y()) >= 4) return std::nullopt;
    const bool strip = g.x() > 1.9 && g.x() < 2.05 && g.y() > -1.6 && g.y() < -0.4;
    return strip ? cv::Vec3b(35, 35, 35) : cv::Vec3b(40, 140, 50);
  };
  const cv::Mat bgr = test::RayCastScene(proj, {640, 480}, RobotTwoMetresAhead(), ground, kLitHall);
  ObstacleOptions o;
  o.ground_rules.min_standing_fraction = 0;  // the rule under test alone (nothing stands on the strip)
  const ObstacleResult r = DetectIn(bgr, proj, ground, o);
  ASSERT_EQ(r.obstacles.size(), 1u);
  EXPECT_NEAR(r.obstacles[0].ego_m.y(), 0.30, 0.1);
  EXPECT_TRUE(std::any_of(r.rejected.begin(), r.rejected.end(),
                          [](const ObstacleResult::Rejection& j) { return j.reason == "wider than a robot's feet"; }));
  o.ground_rules.max_width_m = 1.5;
  EXPECT_EQ(DetectIn(bgr, proj, ground, o).obstacles.size(), 2u);
}

// A dark robot 1.5 m ahead, black from its feet to its shoulders, its arms spread (the torso 1 m
// across): one component whose box is far wider than feet, yet over its lowest 0.15 m only its
// feet and legs. Measured there it is a robot, standing at its feet; measured by its box (always in a
// dark hall) it is not.
TEST(ObstacleWidth, ADarkRobotJoinedToItsWideBodyIsMeasuredAtItsFeet) {
  const Projection proj(Camera(DefaultWideAngleCamera()), test::HeadPose(0.6));
  const cv::Vec3b black(35, 35, 35);
  const std::vector<test::SceneBox> robot = {
      {{1.45, 0.20, 0.0}, {1.59, 0.28, 0.05}, black}, {{1.45, 0.32, 0.0}, {1.59, 0.40, 0.05}, black},  // feet
      {{1.49, 0.21, 0.05}, {1.56, 0.27, 0.55}, black}, {{1.49, 0.33, 0.05}, {1.56, 0.39, 0.55}, black},  // legs
      {{1.50, -0.20, 0.50}, {1.58, 0.80, 0.85}, black},  // torso and spread arms
  };
  const cv::Mat bgr = test::RayCastScene(proj, {640, 480}, robot, PlainField, kLitHall);
  ObstacleOptions o;
  o.ground_rules.min_standing_fraction = 0;  // the width rule alone (its body is as black as its feet)
  const ObstacleResult r = DetectIn(bgr, proj, PlainField, o);
  ASSERT_EQ(r.obstacles.size(), 1u);
  EXPECT_NEAR(r.obstacles[0].ego_m.x(), 1.45, 0.1);
  EXPECT_NEAR(r.obstacles[0].ego_m.y(), 0.30, 0.1);
  const auto too_wide = [](const ObstacleResult& x) {
    return x.obstacles.empty() && std::any_of(x.rejected.begin(), x.rejected.end(), [](const ObstacleResult::Rejection& j) {
             return j.reason == "wider than a robot's feet";
           });
  };
  // In a dark hall (the unlit floor and shadows join feet into ragged components) its box counts.
  EXPECT_TRUE(too_wide(DetectIn(test::RayCastScene(proj, {640, 480}, robot, PlainField, kDarkHall), proj, PlainField, o)));
  o.ground_rules.feet_height_m = 0;  // its box's width
  EXPECT_TRUE(too_wide(DetectIn(bgr, proj, PlainField, o)));
}

// A goal post in its own shade (dark grey, 1.2 m high, 0.1 m across as a round post's silhouette:
// a bar 0.05 m deep, so the box's corners do not widen it) 1.5 m ahead to the right, beside the
// robot of the tests above: a lone dark bar as thin as a post and far taller than a foot is no robot.
TEST(ObstaclePostInShade, ALoneTallThinDarkBarIsAPostNotARobot) {
  const Projection proj(Camera(DefaultWideAngleCamera()), test::HeadPose(0.6));
  std::vector<test::SceneBox> scene = RobotTwoMetresAhead();
  scene.push_back({{1.45, -0.45, 0.0}, {1.50, -0.35, 1.2}, {30, 30, 30}});
  const cv::Mat bgr = test::RayCastScene(proj, {640, 480}, scene, PlainField, kLitHall);
  const ObstacleResult r = DetectIn(bgr, proj, PlainField, ObstacleOptions{});
  ASSERT_EQ(r.obstacles.size(), 1u);
  EXPECT_NEAR(r.obstacles[0].ego_m.y(), 0.30, 0.1);
  EXPECT_TRUE(std::any_of(r.rejected.begin(), r.rejected.end(), [](const ObstacleResult::Rejection& j) {
    return j.reason.find("as thin as a goal post") != std::string::npos;
  }));
  // Without the rule the post is an obstacle at its foot.
  ObstacleOptions off;
  off.grouping.post_min_height_m = 0;
  const ObstacleResult both = DetectIn(bgr, proj, PlainField, off);
  ASSERT_EQ(both.obstacles.size(), 2u);
  EXPECT_TRUE(std::any_of(both.obstacles.begin(), both.obstacles.end(),
                          [](const ObstacleDetection& d) { return std::abs(d.ego_m.y() + 0.4) < 0.1 && std::abs(d.ego_m.x() - 1.45) < 0.15; }));
}

// A robot black up to its knees: each leg alone is as tall and thin as a post, but two stand side
// by side, so it stays a robot.
TEST(ObstaclePostInShade, ARobotBlackToItsKneesIsStillARobot) {
  const Projection proj(Camera(DefaultWideAngleCamera()), test::HeadPose(0.6));
  std::vector<test::SceneBox> scene = RobotTwoMetresAhead();
  scene[2].bgr = scene[3].bgr = cv::Vec3b(40, 40, 40);  // the legs as black as the feet
  const cv::Mat bgr = test::RayCastScene(proj, {640, 480}, scene, PlainField, kLitHall);
  const ObstacleResult r = DetectIn(bgr, proj, PlainField, ObstacleOptions{});
  ASSERT_EQ(r.obstacles.size(), 1u);
  EXPECT_NEAR(r.obstacles[0].ego_m.x(), 1.95, 0.1);
  EXPECT_NEAR(r.obstacles[0].ego_m.y(), 0.30, 0.1);
}

// Without a camera pose (a foreign image): a hand-drawn frame, green field below row 150 under a
// grey hall, a robot standing on it (two black feet side by side, touching, grey legs above them)
// and, at the image's bottom edge, the black of the own body.
class NoPoseObstacleTest : public ::testing::Test {
 protected:
  NoPoseObstacleTest() : proj_(Camera(PinholeCamera({640, 480}, 70.0 * M_PI / 180.0)), Eigen::Isometry3d::Identity()) {
    bgr_ = cv::Mat(480, 640, CV_8UC3, cv::Scalar(150, 150, 150));
    bgr_.rowRange(150, 480).setTo(cv::Scalar(40, 140, 50));
    const cv::Scalar black(20, 20, 20), grey(170, 170, 170);
    cv::rectangle(bgr_, cv::Rect(300, 200, 10, 80), grey, cv::FILLED);     // legs
    cv::rectangle(bgr_, cv::Rect(314, 200, 10, 80), grey, cv::FILLED);
    cv::rectangle(bgr_, cv::Rect(294, 280, 16, 10), black, cv::FILLED);    // left foot
    cv::rectangle(bgr_, cv::Rect(311, 280, 16, 10), black, cv::FILLED);    // right foot, 1 px apart
    cv::rectangle(bgr_, cv::Rect(200, 440, 240, 40), black, cv::FILLED);   // the own body
  }

  ObstacleResult Detect(const ObstacleOptions& o) const {
    PipelineConfig config;
    config.obstacles = o;
    test::SceneFrame scene(bgr_, proj_, config, test::WithoutPose{});
    return DetectObstacles(scene.ctx(), o);
  }

  Projection proj_;
  cv::Mat bgr_;
};

TEST_F(NoPoseObstacleTest, TheRobotIsFoundInTheImageAndTheOwnBodyIsNot) {
  const ObstacleResult r = Detect(ObstacleOptions{});
  ASSERT_EQ(r.obstacles.size(), 1u);
  const ObstacleDetection& o = r.obstacles[0];
  // Both feet, one robot: its foot point between them on their lowest row, no ego position.
  EXPECT_NEAR(o.foot_px.x(), 310.0, 3.0);
  EXPECT_NEAR(o.foot_px.y(), 289.0, 1.0);
  EXPECT_NEAR(o.box_px[0], 294.0, 1.0);
  EXPECT_NEAR(o.box_px[2], 33.0, 2.0);
  EXPECT_EQ(o.ego_m, Eigen::Vector2d::Zero());
  EXPECT_TRUE(std::any_of(r.rejected.begin(), r.rejected.end(), [](const ObstacleResult::Rejection& j) {
    return j.reason == "no field under it (the own body?)" && j.box_px.y >= 430;
  }));
}

}  // namespace
}  // namespace sv::vision
