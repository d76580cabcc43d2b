// The ground truth's "expected observable" flags follow the paper's Table I criteria: scenes built
// on either side of each threshold (ball at 3.9 vs 4.1 m, a line run of 1.1 vs 0.9 m, a goal post
// 35 vs 25 px from the image edge, ...), and invariants over a rendered sequence.
#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/core.hpp>

#include "tests/support/synth_view.h"
#include "vision/synth/synth_sequence.h"

namespace sv {
namespace {

using vision::FieldPose;
using vision::Scene;

Scene Field() { return vision::MakeFieldScene(vision::FieldDimensions{}); }

test::SynthView WithBall(const Eigen::Vector2d& ball_in_field, const FieldPose& pose, double yaw = 0.0,
                         double pitch = 0.3) {
  Scene s = Field();
  vision::AddBall(s, ball_in_field);
  return test::RenderView(std::move(s), pose, yaw, pitch);
}

const vision::TruthLine* Line(const vision::FrameTruth& t, const std::string& name) {
  for (const auto& l : t.lines)
    if (l.name == name) return &l;
  return nullptr;
}

TEST(TruthBuilderTest, BallIsObservableUpToFourMetres) {
  const FieldPose pose{-2.0, 0.0, 0.0};
  const test::SynthView near = WithBall({1.9, 0.3}, pose), far = WithBall({2.1, 0.3}, pose);
  ASSERT_EQ(near.truth.balls.size(), 1u);
  const vision::TruthBall& a = near.truth.balls[0];
  const vision::TruthBall& b = far.truth.balls[0];
  EXPECT_NEAR(a.distance_m, std::hypot(3.9, 0.3), 1e-9);
  EXPECT_NEAR(a.ego_m.x(), 3.9, 1e-9);
  EXPECT_GE(a.visible_fraction, 0.9);
  EXPECT_GE(b.visible_fraction, 0.9);
  EXPECT_TRUE(a.in_field);
  EXPECT_TRUE(a.projected);
  EXPECT_TRUE(a.observable) << "3.91 m";
  EXPECT_FALSE(b.observable) << "4.11 m";
  EXPECT_GT(a.radius_px, b.radius_px);
  EXPECT_GT(a.radius_px, 3.0);
}

TEST(TruthBuilderTest, BallMustLieCompletelyInsideTheLines) {
  // Touch line centre at y = 3, outer edge 3.025; the ball's radius is 0.1.
  const FieldPose pose{1.0, 1.0, M_PI / 2};
  const test::SynthView inside = WithBall({1.0, 2.92}, pose), outside = WithBall({1.0, 2.94}, pose);
  EXPECT_TRUE(inside.truth.balls[0].in_field);
  EXPECT_TRUE(inside.truth.balls[0].observable);
  EXPECT_FALSE(outside.truth.balls[0].in_field);
  EXPECT_FALSE(outside.truth.balls[0].observable);
  EXPECT_GE(outside.truth.balls[0].visible_fraction, 0.9);
}

TEST(TruthBuilderTest, BallNeedsAThirdVisible) {
  const FieldPose pose{-2.0, 0.0, 0.0};
  Scene hidden = Field(), half = Field();
  vision::AddBall(hidden, {0.0, 0.4});
  vision::AddBox(hidden, {-1.0, 0.2}, 0.0, {0.2, 0.6, 0.8}, vision::AlbedoFromSrgb(230, 230, 230));
  vision::AddBall(half, {0.0, 0.4});
  // A box whose edge is on the line of sight to the ball's centre: about half the ball is hidden.
  vision::AddBox(half, {-1.0, 0.2 + 0.2}, 0.0, {0.2, 0.4, 0.8}, vision::AlbedoFromSrgb(230, 230, 230));
  const test::SynthView h = test::RenderView(std::move(hidden), pose, 0.0, 0.3);
  const test::SynthView p = test::RenderView(std::move(half), pose, 0.0, 0.3);
  EXPECT_EQ(h.truth.balls[0].visible_fraction, 0.0);
  EXPECT_FALSE(h.truth.balls[0].observable);
  EXPECT_GT(p.truth.balls[0].visible_fraction, 0.3);
  EXPECT_LT(p.truth.balls[0].visible_fraction, 0.7);
  EXPECT_EQ(p.truth.balls[0].observable, p.truth.balls[0].visible_fraction >= 1.0 / 3);
}

TEST(TruthBuilderTest, BallCutByTheImageEdgeIsPartlyVisible) {
  const FieldPose pose{-2.0, 0.0, 0.0};
  const Eigen::Vector3d ball_ego(1.5, 0.0, 0.1);
  // The head yaw that puts the ball's centre on the right image edge (projection only).
  double best_yaw = 0, best = 1e9;
  for (double yaw = 0.0; yaw <= 1.4; yaw += 0.002) {
    const vision::Projection p(
        test::SharedRenderer().camera(),
        vision::EgoFromCamera(vision::RobotDescription{}, vision::KinematicState{0, 0, 0.45, yaw, 0.5}));
    const auto px = p.EgoToPixel(ball_ego);
    if (px && std::abs(px->x() - 639.5) < best) {
      best = std::abs(px->x() - 639.5);
      best_yaw = yaw;
    }
  }
  ASSERT_LT(best, 2.0);
  const test::SynthView v = WithBall({-0.5, 0.0}, pose, best_yaw, 0.5);
  EXPECT_GT(v.truth.balls[0].visible_fraction, 0.3);
  EXPECT_LT(v.truth.balls[0].visible_fraction, 0.7);
}

TEST(TruthBuilderTest, BallBehindTheCameraHasNoPixel) {
  const test::SynthView v = WithBall({-3.0, 0.0}, FieldPose{-2.0, 0.0, 0.0});
  EXPECT_FALSE(v.truth.balls[0].projected);
  EXPECT_EQ(v.truth.balls[0].visible_fraction, 0.0);
  EXPECT_FALSE(v.truth.balls[0].observable);
}

TEST(TruthBuilderTest, LineRunsAreCutAtFourAndAHalfMetres) {
  // The opponent goal line (x = 4.5) seen head-on from distance D: the part within 4.5 m of the
  // robot is the chord 2 sqrt(4.5^2 - D^2): 1.1 m and 0.9 m here.
  const double d_long = std::sqrt(4.5 * 4.5 - 0.55 * 0.55), d_short = std::sqrt(4.5 * 4.5 - 0.45 * 0.45);
  const test::SynthView a = test::RenderView(Field(), FieldPose{4.5 - d_long, 0.0, 0.0}, 0.0, 0.2);
  const test::SynthView b = test::RenderView(Field(), FieldPose{4.5 - d_short, 0.0, 0.0}, 0.0, 0.2);
  const vision::TruthLine* la = Line(a.truth, "goal line opponent");
  const vision::TruthLine* lb = Line(b.truth, "goal line opponent");
  ASSERT_NE(la, nullptr);
  ASSERT_NE(lb, nullptr);
  EXPECT_NEAR(la->length_m, 1.1, 0.045);
  EXPECT_NEAR(lb->length_m, 0.9, 0.045);
  EXPECT_TRUE(la->observable);
  EXPECT_FALSE(lb->observable);
  for (const vision::TruthLine* l : {la, lb}) {
    EXPECT_LE(l->a_m.norm(), 4.5 + 1e-9);
    EXPECT_LE(l->b_m.norm(), 4.5 + 1e-9);
  }
  // Every straight line is listed for false-positive matching, the circle is not a TruthLine.
  EXPECT_EQ(a.truth.field_lines.size(), vision::FieldLines(vision::FieldDimensions{}).size());
  for (const auto& l : a.truth.lines) {
    const auto& all = a.truth.field_lines;
    EXPECT_TRUE(std::any_of(all.begin(), all.end(), [&](const vision::TruthFieldLine& f) { return f.name == l.name; }))
        << l.name;
  }
}

TEST(TruthBuilderTest, AnOccluderSplitsALine) {
  Scene s = Field();
  vision::AddBox(s, {3.5, 0.0}, 0.0, {0.3, 0.3, 0.5}, vision::AlbedoFromSrgb(230, 230, 230));
  const test::SynthView v = test::RenderView(std::move(s), FieldPose{1.5, 0.0, 0.0}, 0.0, 0.45);
  std::vector<const vision::TruthLine*> pieces;
  for (const auto& l : v.truth.lines)
    if (l.name == "goal area opponent front") pieces.push_back(&l);
  ASSERT_EQ(pieces.size(), 2u);
  for (const auto* l : pieces) {
    EXPECT_GT(l->length_m, 1.5);
    EXPECT_TRUE(l->observable);
    // The gap is around the box (ego y in about [-0.15, 0.15], widened by perspective).
    EXPECT_GT(std::min(std::abs(l->a_m.y()), std::abs(l->b_m.y())), 0.14);
  }
}

// Smallest distance of the in-image part of a post's axis from the image edges (px), by projection.
double PostEdgeMargin(const vision::Projection& p, const Eigen::Vector2d& base_ego, double height) {
  double margin = 1e9;
  const auto& m = p.camera().model();
  for (int i = 0; i <= 400; ++i) {
    const auto px = p.EgoToPixel({base_ego.x(), base_ego.y(), height * i / 400});
    if (!px || !m.InImage(*px)) continue;
    margin = std::min({margin, px->x() + 0.5, px->y() + 0.5, m.width() - 0.5 - px->x(), m.height() - 0.5 - px->y()});
  }
  return margin;
}

TEST(TruthBuilderTest, GoalPostNeedsThirtyPixelsFromTheEdges) {
  const FieldPose pose{2.0, 0.0, 0.0};
  const Scene scene = Field();
  const vision::SceneGoalPost& post = scene.goal_posts.at(2);  // opponent left: ego (2.5, 1.3)
  const Eigen::Vector2d base(post.base_in_field.x() - 2.0, post.base_in_field.y());
  // Head yaws (looking right of it) that put the post 35 px and 25 px from the left image edge.
  double yaw_in = 0, yaw_out = 0, err_in = 1e9, err_out = 1e9;
  for (double yaw = -1.2; yaw <= 0.0; yaw += 0.001) {
    const vision::Projection p(
        test::SharedRenderer().camera(),
        vision::EgoFromCamera(vision::RobotDescription{}, vision::KinematicState{0, 0, 0.45, yaw, 0.4}));
    const double m = PostEdgeMargin(p, base, post.height_m);
    if (std::abs(m - 35) < err_in) {
      err_in = std::abs(m - 35);
      yaw_in = yaw;
    }
    if (std::abs(m - 25) < err_out) {
      err_out = std::abs(m - 25);
      yaw_out = yaw;
    }
  }
  ASSERT_LT(err_in, 1.0);
  ASSERT_LT(err_out, 1.0);
  const test::SynthView in = test::RenderView(scene, pose, yaw_in, 0.4);
  const test::SynthView out = test::RenderView(scene, pose, yaw_out, 0.4);
  const vision::TruthGoalPost& a = in.truth.goal_posts.at(2);
  const vision::TruthGoalPost& b = out.truth.goal_posts.at(2);
  EXPECT_NEAR(a.distance_m, base.norm(), 1e-9);
  EXPECT_TRUE(a.base_visible);
  EXPECT_TRUE(b.base_visible);
  EXPECT_TRUE(a.margin_ok) << "35 px from the edge";
  EXPECT_FALSE(b.margin_ok) << "25 px from the edge";
  EXPECT_TRUE(a.observable);
  EXPECT_FALSE(b.observable);
  EXPECT_TRUE(a.projected);
  EXPECT_NEAR((a.base_px - *in.projection().EgoToPixel({base.x(), base.y(), 0.0})).norm(), 0.0, 1e-9);
}

TEST(TruthBuilderTest, GoalPostsBeyondFiveMetresAreNotObservable) {
  const test::SynthView v = test::RenderView(Field(), FieldPose{-1.0, 0.0, 0.0}, 0.0, 0.2);
  for (const int k : {2, 3}) {
    const vision::TruthGoalPost& g = v.truth.goal_posts.at(static_cast<size_t>(k));
    EXPECT_GT(g.distance_m, 5.0);
    EXPECT_TRUE(g.base_visible) << k;
    EXPECT_TRUE(g.margin_ok) << k;
    EXPECT_FALSE(g.observable) << k;
  }
  const test::SynthView near = test::RenderView(Field(), FieldPose{0.5, 0.0, 0.0}, 0.0, 0.2);
  for (const int k : {2, 3}) EXPECT_TRUE(near.truth.goal_posts.at(static_cast<size_t>(k)).observable) << k;
  // The own goal is behind the robot.
  EXPECT_FALSE(near.truth.goal_posts.at(0).base_visible);
  EXPECT_FALSE(near.truth.goal_posts.at(0).projected);
}

TEST(TruthBuilderTest, RobotFeetMustBeCompletelyVisible) {
  const FieldPose pose{0.0, 0.0, 0.0};
  Scene free_view = Field(), blocked = Field();
  vision::AddRobot(free_view, {1.5, 0.3, M_PI - 0.3});  // facing the camera: neither foot behind a leg
  vision::AddRobot(blocked, {1.5, 0.3, M_PI - 0.3});
  // A ball in front of the robot's feet, on the line of sight.
  vision::AddBall(blocked, {1.25, 0.25});
  const test::SynthView a = test::RenderView(std::move(free_view), pose, 0.0, 0.5);
  const test::SynthView b = test::RenderView(std::move(blocked), pose, 0.0, 0.5);
  const test::SynthView c = test::RenderView(a.scene, pose, -1.2, 0.5);  // looking away: the robot is 80 deg off-axis
  ASSERT_EQ(a.truth.robots.size(), 1u);
  EXPECT_NEAR(a.truth.robots[0].ego_m.x(), 1.5, 1e-9);
  EXPECT_TRUE(a.truth.robots[0].feet_visible);
  EXPECT_TRUE(a.truth.robots[0].observable);
  EXPECT_EQ(a.truth.robots[0].feet_px.size(), 2u);
  EXPECT_FALSE(b.truth.robots[0].feet_visible);
  EXPECT_FALSE(c.truth.robots[0].feet_visible);
  // The feet are black in the image (the toes: in front of the leg standing on the foot).
  for (size_t k = 0; k < 2; ++k) {
    const Eigen::Vector3d toe = a.Ego(a.scene.robots[0].field_from_foot[k] * Eigen::Vector3d(0.07, 0.0, 0.02));
    const Eigen::Vector2d f = *a.projection().EgoToPixel(toe);
    const cv::Vec3b colour =
        a.out.bgr.at<cv::Vec3b>(static_cast<int>(std::lround(f.y())), static_cast<int>(std::lround(f.x())));
    EXPECT_LT(std::max({colour[0], colour[1], colour[2]}), 45) << "foot " << k;
  }
}

TEST(TruthBuilderTest, CentreCircleNeedsAThirdVisible) {
  const test::SynthView facing = test::RenderView(Field(), FieldPose{-1.5, 0.0, 0.0}, 0.0, 0.5);
  const test::SynthView away = test::RenderView(Field(), FieldPose{-1.5, 0.0, M_PI}, 0.0, 0.5);
  ASSERT_TRUE(facing.truth.centre_circle.has_value());
  EXPECT_GT(facing.truth.centre_circle->visible_fraction, 0.9);
  EXPECT_TRUE(facing.truth.centre_circle->observable);
  EXPECT_TRUE(facing.truth.centre_circle->center_in_image);
  EXPECT_NEAR(facing.truth.centre_circle->center_m.x(), 1.5, 1e-9);
  EXPECT_EQ(away.truth.centre_circle->visible_fraction, 0.0);
  EXPECT_FALSE(away.truth.centre_circle->observable);
  EXPECT_FALSE(away.truth.centre_circle->center_in_image);
}

TEST(TruthBuilderTest, FlagsFollowTheCriteriaOverARenderedSequence) {
  vision::SynthSequenceOptions o;
  o.frames = 80;
  o.seed = 5;
  vision::SynthSequence seq(o);
  const vision::TruthOptions crit;
  int balls_observable = 0, lines_observable = 0, frames = 0;
  for (int64_t i = 3; i < o.frames; i += 10) {
    const vision::SynthFrameSpec s = seq.Frame(i);
    const vision::RenderOutput out =
        test::SharedRenderer().Render(*s.scene, s.field_from_camera, s.illumination, s.own_body);
    const vision::FrameTruth t = vision::BuildFrameTruth(
        *s.scene, vision::Projection(test::SharedRenderer().camera(), s.ego_from_camera), s.robot_pose, out);
    ++frames;
    const double area =
        static_cast<double>(cv::countNonZero(out.field_mask)) / static_cast<double>(out.field_mask.total());
    EXPECT_DOUBLE_EQ(t.field_boundary.area_fraction, area);
    EXPECT_EQ(t.field_boundary.observable, area >= crit.field_min_area_fraction);
    ASSERT_EQ(t.balls.size(), s.scene->balls.size());
    for (const auto& b : t.balls) {
      EXPECT_EQ(b.observable, b.visible_fraction >= 1.0 / 3 && b.in_field && b.distance_m <= 4.0);
      EXPECT_NEAR(b.distance_m, b.ego_m.norm(), 1e-9);
      balls_observable += b.observable;
    }
    for (const auto& l : t.lines) {
      EXPECT_EQ(l.observable, l.length_m >= 1.0);
      EXPECT_LE(l.a_m.norm(), 4.5 + 1e-9);
      EXPECT_LE(l.b_m.norm(), 4.5 + 1e-9);
      EXPECT_NEAR(l.length_m, (l.b_m - l.a_m).norm(), 1e-9);
      lines_observable += l.observable;
    }
    ASSERT_TRUE(t.centre_circle.has_value());
    EXPECT_EQ(t.centre_circle->observable, t.centre_circle->visible_fraction >= 1.0 / 3);
    ASSERT_EQ(t.goal_posts.size(), 4u);
    for (const auto& g : t.goal_posts) EXPECT_EQ(g.observable, g.distance_m <= 5.0 && g.base_visible && g.margin_ok);
    ASSERT_EQ(t.robots.size(), s.scene->robots.size());
    for (const auto& r : t.robots) EXPECT_EQ(r.observable, r.feet_visible);
  }
  EXPECT_EQ(frames, 8);
  EXPECT_GT(balls_observable, 0);
  EXPECT_GT(lines_observable, 0);
}

}  // namespace
}  // namespace sv
