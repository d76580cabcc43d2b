// The renderer's geometry against the projection code: what Projection::EgoToPixel says about a
// ball, a goal post, a field line and the carpet's edge is where the rendered image has them.
#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/core.hpp>

#include "tests/support/synth_view.h"
#include "vision/synth/rng.h"
#include "vision/synth/synth_sequence.h"

namespace sv {
namespace {

using vision::FieldPose;
using vision::Scene;

// Robot at field (2.5, 0.5) facing the opponent goal, head 0.5 rad down: the ball at field
// (3.8, 1.0) is ego (1.3, 0.5); the goal area's front line x = 3.5 is ego x = 1.0; the opponent
// posts (4.5, +-1.3) are ego (2.0, 0.8) and (2.0, -1.8).
class RendererGeometryTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    Scene scene = vision::MakeFieldScene(vision::FieldDimensions{});
    vision::AddBall(scene, {3.8, 1.0});
    view_ = new test::SynthView(test::RenderView(std::move(scene), FieldPose{2.5, 0.5, 0.0}, 0.0, 0.5));
  }
  static void TearDownTestSuite() {
    delete view_;
    view_ = nullptr;
  }
  static Eigen::Vector2d Px(const Eigen::Vector3d& ego) {
    const auto p = view_->projection().EgoToPixel(ego);
    EXPECT_TRUE(p.has_value());
    return p.value_or(Eigen::Vector2d(-100, -100));
  }
  static uint16_t Id(const Eigen::Vector2d& px) {
    return view_->out.object_ids.at<uint16_t>(static_cast<int>(std::lround(px.y())),
                                              static_cast<int>(std::lround(px.x())));
  }
  static double Value(const Eigen::Vector2d& px) {  // HSV's V: the largest channel
    const cv::Vec3b c =
        view_->out.bgr.at<cv::Vec3b>(static_cast<int>(std::lround(px.y())), static_cast<int>(std::lround(px.x())));
    return std::max({c[0], c[1], c[2]});
  }
  static test::SynthView* view_;
};
test::SynthView* RendererGeometryTest::view_ = nullptr;

TEST_F(RendererGeometryTest, OutputsHaveTheCameraSizeAndTypes) {
  EXPECT_EQ(view_->out.bgr.type(), CV_8UC3);
  EXPECT_EQ(view_->out.object_ids.type(), CV_16U);
  EXPECT_EQ(view_->out.field_mask.type(), CV_8U);
  EXPECT_EQ(view_->out.bgr.cols, 640);
  EXPECT_EQ(view_->out.bgr.rows, 480);
}

TEST_F(RendererGeometryTest, BallIsWhereTheProjectionSays) {
  const vision::SceneBall& ball = view_->scene.balls.at(0);
  const Eigen::Vector3d c = view_->Ego(ball.center_in_field);
  const Eigen::Vector2d centre = Px(c);
  ASSERT_TRUE(view_->projection().camera().model().InImage(centre, 20));
  // Apparent radius along the image row, from the projection of the ball's side.
  const Eigen::Vector3d view_dir = (c - view_->projection().camera_position_in_ego()).normalized();
  const Eigen::Vector3d side = view_dir.cross(Eigen::Vector3d::UnitZ()).normalized();
  const double r_px = (Px(c + ball.radius_m * side) - centre).norm();
  EXPECT_GT(r_px, 10.0);
  EXPECT_EQ(Id(centre), ball.id);
  for (int k = 0; k < 8; ++k) {
    const Eigen::Vector2d dir(std::cos(k * M_PI / 4), std::sin(k * M_PI / 4));
    EXPECT_EQ(Id(centre + 0.75 * r_px * dir), ball.id) << "inside, direction " << k;
    EXPECT_NE(Id(centre + 1.35 * r_px * dir), ball.id) << "outside, direction " << k;
  }
  // Mostly white: the ball's pixels are bright.
  EXPECT_GT(Value(centre + 0.3 * r_px * Eigen::Vector2d(1, 0)) + Value(centre + 0.3 * r_px * Eigen::Vector2d(-1, 0)) +
                Value(centre + 0.3 * r_px * Eigen::Vector2d(0, -1)),
            200.0);
}

TEST_F(RendererGeometryTest, GoalPostIsWhereTheProjectionSays) {
  for (const int k : {2, 3}) {  // the opponent posts
    const vision::SceneGoalPost& post = view_->scene.goal_posts.at(static_cast<size_t>(k));
    const Eigen::Vector3d base = view_->Ego({post.base_in_field.x(), post.base_in_field.y(), 0.0});
    for (const double z : {0.04, 0.3, 0.6}) {
      const Eigen::Vector3d axis(base.x(), base.y(), z);
      const Eigen::Vector2d px = Px(axis);
      if (!view_->projection().camera().model().InImage(px, 2)) continue;
      const Eigen::Vector3d side = axis.cross(Eigen::Vector3d::UnitZ()).normalized();
      const double r_px = (Px(axis + post.radius_m * side) - px).norm();
      EXPECT_EQ(Id(px), post.id) << "post " << k << " z " << z;
      EXPECT_NE(Id(px + Eigen::Vector2d(2.5 * r_px + 1.5, 0)), post.id) << "post " << k << " z " << z;
      EXPECT_NE(Id(px - Eigen::Vector2d(2.5 * r_px + 1.5, 0)), post.id) << "post " << k << " z " << z;
    }
  }
  // The base of the near opponent post is in view and white.
  const vision::SceneGoalPost& left = view_->scene.goal_posts.at(2);
  const Eigen::Vector2d px = Px(view_->Ego({left.base_in_field.x(), left.base_in_field.y(), 0.2}));
  EXPECT_GT(Value(px), 170.0);
}

TEST_F(RendererGeometryTest, FieldLineIsWhereTheProjectionSaysAndModeratelyBright) {
  // Profiles across the line x_ego = 1.0 (the goal area's front line), for y_ego in [-0.8, 0.2].
  double on = 0, beside = 0;
  int n = 0;
  std::vector<double> profile(31, 0.0);
  for (double y = -0.8; y <= 0.2; y += 0.05) {
    for (int i = 0; i <= 30; ++i) profile[static_cast<size_t>(i)] += Value(Px({0.85 + 0.01 * i, y, 0.0}));
    on += Value(Px({1.0, y, 0.0}));
    beside += 0.5 * (Value(Px({0.85, y, 0.0})) + Value(Px({1.15, y, 0.0})));
    ++n;
  }
  on /= n;
  beside /= n;
  const int peak = static_cast<int>(std::max_element(profile.begin(), profile.end()) - profile.begin());
  EXPECT_NEAR(0.85 + 0.01 * peak, 1.0, 0.021) << "the brightest row across the line";
  EXPECT_GT(on, beside + 25.0) << "painted line brighter than the grass beside it";
  EXPECT_LT(on, 235.0) << "painted on grass: not pure white";
  EXPECT_LT(on, 2.0 * beside) << "only moderately brighter than the grass";
  EXPECT_EQ(Id(Px({1.0, -0.3, 0.0})), vision::kIdCarpet);
}

TEST_F(RendererGeometryTest, FieldMaskIsTheCarpetSeenThroughTheLens) {
  const vision::Projection p = view_->projection();
  const double hx = 4.5 + 0.7, hy = 3.0 + 0.7;
  int checked = 0, wrong = 0;
  for (int v = 0; v < 480; v += 6)
    for (int u = 0; u < 640; u += 6) {
      const auto g = p.PixelToGround({static_cast<double>(u), static_cast<double>(v)});
      if (!g) {
        EXPECT_EQ(view_->out.field_mask.at<uint8_t>(v, u), 0) << u << "," << v;
        continue;
      }
      const Eigen::Vector3d f = view_->Field({g->x(), g->y(), 0.0});
      if (std::abs(f.x()) > 8.0 || std::abs(f.y()) > 6.5) continue;  // behind a wall
      const double edge = std::min(std::abs(std::abs(f.x()) - hx), std::abs(std::abs(f.y()) - hy));
      if (edge < 0.05) continue;
      const bool carpet = std::abs(f.x()) <= hx && std::abs(f.y()) <= hy;
      ++checked;
      if ((view_->out.field_mask.at<uint8_t>(v, u) == 255) != carpet) ++wrong;
    }
  EXPECT_GT(checked, 2000);
  EXPECT_EQ(wrong, 0);
}

TEST(RendererTest, SameInputsGiveTheSameBytesAndTheNoiseSeedMatters) {
  Scene scene = vision::MakeFieldScene(vision::FieldDimensions{});
  vision::AddBall(scene, {1.0, 0.2});
  vision::AddRobot(scene, {1.8, -0.4, 2.0});
  vision::Rng rng(7);
  vision::Illumination il =
      vision::DrawIllumination(vision::Lighting::kNatural, rng, {-0.5, 0}, {1, 0}, vision::FieldDimensions{});
  il.noise_seed = 11;
  const Eigen::Isometry3d cam =
      FieldPose{-0.5, 0.0, 0.1}.FieldFromEgo3d() *
      vision::EgoFromCamera(vision::RobotDescription{}, vision::KinematicState{0.0, 0.05, 0.45, 0.2, 0.45});
  const vision::Renderer& r = test::SharedRenderer();
  const vision::RenderOutput a = r.Render(scene, cam, il), b = r.Render(scene, cam, il);
  EXPECT_EQ(cv::norm(a.bgr, b.bgr, cv::NORM_INF), 0.0);
  EXPECT_EQ(cv::norm(a.object_ids, b.object_ids, cv::NORM_INF), 0.0);
  il.noise_seed = 12;
  const vision::RenderOutput c = r.Render(scene, cam, il);
  EXPECT_GT(cv::norm(a.bgr, c.bgr, cv::NORM_L1), 0.0);
  EXPECT_EQ(cv::norm(a.object_ids, c.object_ids, cv::NORM_INF), 0.0);
}

TEST(RendererTest, TileCullingNeverDropsASurface) {
  // Coarse and fine tiles cull differently; the id buffers must agree exactly.
  Scene scene = vision::MakeFieldScene(vision::FieldDimensions{});
  for (int i = 0; i < 3; ++i) vision::AddBall(scene, {3.0 + 0.4 * i, -0.5 + 0.5 * i});
  vision::AddRobot(scene, {2.6, 0.8, 1.0});
  vision::AddPerson(scene, {4.0, 4.2}, 0.0, 1.8, vision::AlbedoFromSrgb(200, 40, 40),
                    vision::AlbedoFromSrgb(30, 30, 40));
  vision::RendererOptions fine;
  fine.tile_px = 4;
  const vision::Renderer fine_renderer(test::SharedRenderer().camera(), vision::FieldDimensions{}, fine);
  const Eigen::Isometry3d cam =
      FieldPose{1.0, 0.0, 0.3}.FieldFromEgo3d() *
      vision::EgoFromCamera(vision::RobotDescription{}, vision::KinematicState{0, 0, 0.45, 0.1, 0.3});
  const vision::RenderOutput a = test::SharedRenderer().Render(scene, cam, test::CleanLighting());
  const vision::RenderOutput b = fine_renderer.Render(scene, cam, test::CleanLighting());
  EXPECT_EQ(cv::norm(a.object_ids, b.object_ids, cv::NORM_INF), 0.0);
  EXPECT_EQ(cv::norm(a.bgr, b.bgr, cv::NORM_INF), 0.0);
}

TEST(RendererTest, OwnBodyIsCulledExactlyAndRenderedDeterministically) {
  // The own legs stand right under the camera, across its plane; the culled render must equal the
  // unculled reference, shadows included, and repeat byte for byte.
  Scene scene = vision::MakeFieldScene(vision::FieldDimensions{});
  vision::AddBall(scene, {1.4, 0.1});
  vision::RendererOptions unculled;
  unculled.tile_culling = false;
  const vision::Renderer reference(test::SharedRenderer().camera(), vision::FieldDimensions{}, unculled);
  vision::Rng rng(5);
  vision::Illumination il =
      vision::DrawIllumination(vision::Lighting::kNatural, rng, {1.0, 0}, {2, 0}, vision::FieldDimensions{});
  const FieldPose pose{1.0, 0.0, 0.2};
  vision::RobotLook walking;
  walking.stride_m = 0.04;
  const vision::OwnBody own = vision::MakeOwnBody(pose, walking);
  for (const double pitch : {0.3, 0.75, 1.0}) {
    const Eigen::Isometry3d cam =
        pose.FieldFromEgo3d() *
        vision::EgoFromCamera(vision::RobotDescription{}, vision::KinematicState{0.02, 0.05, 0.44, 0.5, pitch});
    const vision::RenderOutput a = test::SharedRenderer().Render(scene, cam, il, own);
    const vision::RenderOutput b = reference.Render(scene, cam, il, own);
    const vision::RenderOutput c = test::SharedRenderer().Render(scene, cam, il, own);
    EXPECT_EQ(cv::norm(a.object_ids, b.object_ids, cv::NORM_INF), 0.0) << pitch;
    EXPECT_EQ(cv::norm(a.bgr, b.bgr, cv::NORM_INF), 0.0) << pitch;
    EXPECT_EQ(cv::norm(a.bgr, c.bgr, cv::NORM_INF), 0.0) << pitch;
    EXPECT_EQ(cv::norm(a.object_ids, c.object_ids, cv::NORM_INF), 0.0) << pitch;
    int own_px = 0;
    for (int v = 0; v < 480; ++v)
      for (int u = 0; u < 640; ++u) own_px += vision::IsOwnBodyId(a.object_ids.at<uint16_t>(v, u));
    if (pitch > 0.9) {
      EXPECT_GT(own_px, 1000);
    } else if (pitch < 0.5) {
      EXPECT_EQ(own_px, 0);
    }
  }
}

TEST(RendererTest, CulledFramesEqualTheUnculledReferenceOverASequence) {
  // Rendered sequence frames (every kind of object, the own body, all lighting conditions): tile
  // culling and the bounding spheres only save time, never change a byte.
  vision::SynthSequenceOptions o;
  o.frames = 400;
  o.seed = 12;
  vision::SynthSequence seq(o);
  vision::RendererOptions unculled;
  unculled.tile_culling = false;
  const vision::Renderer reference(test::SharedRenderer().camera(), vision::FieldDimensions{}, unculled);
  for (const int64_t i : {5, 57, 123, 181, 236, 290, 347, 399}) {
    const vision::SynthFrameSpec s = seq.Frame(i);
    const vision::RenderOutput a =
        test::SharedRenderer().Render(*s.scene, s.field_from_camera, s.illumination, s.own_body);
    const vision::RenderOutput b = reference.Render(*s.scene, s.field_from_camera, s.illumination, s.own_body);
    EXPECT_EQ(cv::norm(a.object_ids, b.object_ids, cv::NORM_INF), 0.0) << i;
    EXPECT_EQ(cv::norm(a.bgr, b.bgr, cv::NORM_INF), 0.0) << i;
  }
}

TEST(RendererTest, ObjectsBehindAndBesideTheCameraAreHandled) {
  // A long box beside the robot straddles the camera's plane (no finite projection of its
  // bounding box: drawn in every tile); a box behind the camera is culled.
  Scene scene = vision::MakeFieldScene(vision::FieldDimensions{});
  vision::AddBox(scene, {-1.0, 0.0}, 0.0, {0.3, 0.3, 1.5}, vision::AlbedoFromSrgb(200, 200, 200));
  const uint16_t behind = scene.primitives.back().id;
  vision::AddBox(scene, {0.0, 1.0}, 0.0, {4.0, 0.2, 2.0}, vision::AlbedoFromSrgb(200, 0, 0));
  const uint16_t beside = scene.primitives.back().id;
  const FieldPose pose{0.0, 0.0, 0.0};
  const test::SynthView view = test::RenderView(std::move(scene), pose, 0.3, 0.2);
  const vision::Projection p = view.projection();
  int seen = 0;
  for (const double x : {0.6, 1.0, 1.5}) {
    const auto px = p.EgoToPixel({x, 0.9, 0.8});
    ASSERT_TRUE(px && p.camera().model().InImage(*px)) << x;
    EXPECT_EQ(view.out.object_ids.at<uint16_t>(static_cast<int>(std::lround(px->y())),
                                               static_cast<int>(std::lround(px->x()))),
              beside)
        << x;
    ++seen;
  }
  EXPECT_EQ(seen, 3);
  for (int v = 0; v < 480; ++v)
    for (int u = 0; u < 640; ++u) ASSERT_NE(view.out.object_ids.at<uint16_t>(v, u), behind);
}

}  // namespace
}  // namespace sv
