#include "vision/geometry/projection.h"

#include <random>

#include <gtest/gtest.h>

#include "vision/geometry/kinematics.h"

namespace sv::vision {
namespace {

Projection MakeProjection(double head_pitch, double head_yaw = 0.0, double roll = 0.0) {
  KinematicState s;
  s.head_pitch_rad = head_pitch;
  s.head_yaw_rad = head_yaw;
  s.torso_roll_rad = roll;
  return Projection(Camera(DefaultWideAngleCamera()), EgoFromCamera(RobotDescription{}, s));
}

TEST(ProjectionTest, GroundPointsRoundTripThroughTheImage) {
  for (const double pitch : {0.2, 0.6, 1.0}) {
    const Projection proj = MakeProjection(pitch, 0.3, 0.05);
    int seen = 0;
    for (double x = -2.0; x <= 6.0; x += 0.25)
      for (double y = -5.0; y <= 5.0; y += 0.25) {
        const Eigen::Vector3d p(x, y, 0.0);
        const auto px = proj.EgoToPixel(p);
        if (!px || !proj.camera().model().InImage(*px)) continue;
        const auto back = proj.PixelToGround(*px);
        ASSERT_TRUE(back.has_value()) << x << "," << y;
        // The tables interpolate: millimetres at several metres.
        EXPECT_LT((*back - p.head<2>()).norm(), 2e-3 * std::max(1.0, (p - proj.camera_position_in_ego()).squaredNorm()))
            << "pitch " << pitch << " point " << x << "," << y;
        ++seen;
      }
    EXPECT_GT(seen, 100) << "pitch " << pitch;
  }
}

TEST(ProjectionTest, PixelsRoundTripThroughTheGround) {
  const Projection proj = MakeProjection(0.7);
  for (int v = 0; v < 480; v += 8)
    for (int u = 0; u < 640; u += 8) {
      const Eigen::Vector2d px(u, v);
      const auto g = proj.PixelToGround(px, 1e12);
      if (!g) {
        EXPECT_TRUE(proj.IsAboveHorizon(px)) << u << "," << v;
        continue;
      }
      EXPECT_FALSE(proj.IsAboveHorizon(px)) << u << "," << v;
      if (g->norm() > 30.0) continue;  // grazing rays: a pixel spans metres there
      const auto back = proj.EgoToPixel({g->x(), g->y(), 0.0});
      ASSERT_TRUE(back.has_value());
      EXPECT_LT((*back - px).norm(), 0.02) << u << "," << v;
    }
}

TEST(ProjectionTest, PlaneAtHeightAndRangeLimit) {
  const Projection proj = MakeProjection(0.5);
  const Eigen::Vector3d target(2.0, 0.5, 0.3);
  const auto px = proj.EgoToPixel(target);
  ASSERT_TRUE(px.has_value());
  const auto hit = proj.PixelToPlane(*px, 0.3);
  ASSERT_TRUE(hit.has_value());
  EXPECT_LT((*hit - target).norm(), 5e-3);
  EXPECT_FALSE(proj.PixelToPlane(*px, 0.3, 1.0).has_value());  // farther than 1 m
  // A plane above the camera is not met by a downward ray.
  EXPECT_FALSE(proj.PixelToPlane(*px, 2.0).has_value());
}

TEST(ProjectionTest, HeightAboveAGroundPointOfWhatStandsThere) {
  // Points on the vertical through (2, 0.5), below and above the camera, seen off the image's
  // centre: the ray through each passes that vertical at the point's height. For the vertical
  // through a ground point 0.5 m nearer, the height where the ray comes horizontally closest to it.
  const Projection proj = MakeProjection(0.5, 0.3, 0.05);
  for (const double h : {0.0, 0.35, 0.9, 1.2}) {
    const auto px = proj.EgoToPixel({2.0, 0.5, h});
    ASSERT_TRUE(px.has_value());
    const auto height = proj.HeightAbove({2.0, 0.5}, *px);
    ASSERT_TRUE(height.has_value());
    EXPECT_NEAR(*height, h, 5e-3) << h;
    const auto n = proj.EgoToNormalized({2.0, 0.5, h});
    ASSERT_TRUE(n.has_value());
    EXPECT_NEAR(*proj.HeightAboveNormalized({2.0, 0.5}, *n), h, 1e-9) << h;
  }
  const auto px = proj.EgoToPixel({2.0, 0.5, 0.9});
  const Eigen::Vector3d c = proj.camera_position_in_ego(), d = Eigen::Vector3d(2.0, 0.5, 0.9) - c;
  const double t = (Eigen::Vector2d(1.5, 0.5) - c.head<2>()).dot(d.head<2>()) / d.head<2>().squaredNorm();
  EXPECT_NEAR(*proj.HeightAbove({1.5, 0.5}, *px), c.z() + t * d.z(), 5e-3);
  EXPECT_LT(c.z() + t * d.z(), 0.9 - 0.01);
}

TEST(ProjectionTest, HorizonSeparatesUpwardFromDownwardRays) {
  for (const double pitch : {-0.2, 0.3, 0.6}) {
    const Projection proj = MakeProjection(pitch, 0.2, 0.08);
    const auto horizon = proj.Horizon(2.0);
    ASSERT_FALSE(horizon.empty()) << "pitch " << pitch;
    for (const auto& poly : horizon)
      for (const Eigen::Vector2d& px : poly) {
        const auto ray = proj.PixelToRay(px);
        ASSERT_TRUE(ray.has_value());
        EXPECT_NEAR(ray->z(), 0.0, 2e-4) << "pitch " << pitch << " at " << px.transpose();
        // A few pixels down is below the horizon, a few up is above (image y grows downward,
        // and the tilt here is small).
        EXPECT_FALSE(proj.IsAboveHorizon(px + Eigen::Vector2d(0, 4)));
        EXPECT_TRUE(proj.IsAboveHorizon(px - Eigen::Vector2d(0, 4)));
      }
    const cv::Mat below = proj.BelowHorizonMask();
    for (int v = 0; v < 480; v += 6)
      for (int u = 0; u < 640; u += 6)
        EXPECT_EQ(below.at<uint8_t>(v, u) != 0, !proj.IsAboveHorizon({u, v})) << u << "," << v;
  }
}

// The mask decides whole tiles from their bounds; every pixel must still be what the pixel test on
// the table's node gives, wherever the horizon runs, at every step, and on a lens whose image circle
// leaves parts of the frame without a ray.
TEST(ProjectionTest, BelowHorizonMaskIsThePixelTestAtEveryPixel) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> pitch(-0.6, 1.5), yaw(-1.0, 1.0), roll(-0.6, 0.6);
  int crossed = 0;
  for (const CameraModel& model : {DefaultWideAngleCamera(), ExampleFisheyeCamera()}) {
    const Camera camera(model);
    const UndistortionLut& lut = camera.undistortion_lut();
    for (int trial = 0; trial < 12; ++trial) {
      KinematicState s;
      s.head_pitch_rad = pitch(rng);
      s.head_yaw_rad = yaw(rng);
      s.torso_roll_rad = roll(rng);
      const Projection proj(camera, EgoFromCamera(RobotDescription{}, s));
      const Eigen::Vector3d up = proj.camera_from_ego().linear() * Eigen::Vector3d::UnitZ();
      for (const int step : {1, 2, 3, 5}) {
        const cv::Mat mask = proj.BelowHorizonMask(step);
        ASSERT_EQ(mask.rows, (lut.height() + step - 1) / step);
        ASSERT_EQ(mask.cols, (lut.width() + step - 1) / step);
        int below = 0;
        for (int r = 0; r < mask.rows; ++r) {
          const float* xy = lut.RowData(r * step);
          const uint8_t* valid = lut.RowValid(r * step);
          for (int c = 0; c < mask.cols; ++c) {
            const int u = c * step;
            const bool expected = valid[u] && (static_cast<float>(up.x()) * xy[2 * u] + static_cast<float>(up.y()) * xy[2 * u + 1] +
                                               static_cast<float>(up.z())) < 0.0f;
            ASSERT_EQ(mask.at<uint8_t>(r, c), expected ? 255 : 0) << "trial " << trial << " step " << step << " at " << u << "," << r * step;
            below += expected;
          }
        }
        if (below > 0 && below < mask.rows * mask.cols) ++crossed;
      }
    }
  }
  EXPECT_GE(crossed, 40);  // most poses put the horizon across the image
}

TEST(ProjectionTest, FarGroundPointsApproachTheHorizon) {
  const Projection proj = MakeProjection(0.1);
  const auto px = proj.EgoToPixel({1000.0, 0.0, 0.0});
  ASSERT_TRUE(px.has_value());
  const auto ray = proj.PixelToRay(*px);
  ASSERT_TRUE(ray.has_value());
  EXPECT_NEAR(ray->z(), 0.0, 1e-3);
}

TEST(ProjectionTest, NoHorizonWhenLookingStraightDown) {
  KinematicState s;
  const RobotDescription robot;
  Eigen::Isometry3d down = Eigen::Isometry3d::Identity();
  down.translation() = Eigen::Vector3d(0, 0, 0.8);
  down.linear() << 0, -1, 0, -1, 0, 0, 0, 0, -1;  // optical axis along -z
  const Projection proj(Camera(DefaultWideAngleCamera()), down);
  EXPECT_TRUE(proj.Horizon().empty());
  const auto g = proj.PixelToGround({321.4, 238.3});
  ASSERT_TRUE(g.has_value());
  EXPECT_LT(g->norm(), 1e-3);
}

TEST(ProjectionTest, BehindTheCameraIsNotImaged) {
  const Projection proj = MakeProjection(0.0);
  EXPECT_FALSE(proj.EgoToPixel({-3.0, 0.0, 0.0}).has_value());
}

}  // namespace
}  // namespace sv::vision
