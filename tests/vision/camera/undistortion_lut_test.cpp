#include "vision/camera/undistortion_lut.h"

#include <random>

#include <gtest/gtest.h>

#include "vision/camera/camera.h"

namespace sv::vision {
namespace {

TEST(UndistortionLutTest, NodesEqualTheExactSolver) {
  const CameraModel model = DefaultWideAngleCamera();
  const UndistortionLut lut(model);
  for (int v = 0; v < model.height(); v += 7)
    for (int u = 0; u < model.width(); u += 5) {
      Eigen::Vector2d n;
      ASSERT_TRUE(lut.At(u, v, n));
      const UndistortResult exact = model.Undistort({u, v});
      EXPECT_LE((n - exact.normalized).norm(), 1e-6 * std::max(1.0, exact.normalized.norm()));
    }
  Eigen::Vector2d n;
  EXPECT_FALSE(lut.At(-1, 0, n));
  EXPECT_FALSE(lut.At(0, model.height(), n));
}

TEST(UndistortionLutTest, SubPixelQueriesRoundTripWithinOneHundredthOfAPixel) {
  const Camera camera(DefaultWideAngleCamera());
  const CameraModel& model = camera.model();
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-0.5, model.width() - 0.5), v(-0.5, model.height() - 0.5);
  double worst_exact = 0.0, worst_both = 0.0;
  for (int i = 0; i < 200000; ++i) {
    const Eigen::Vector2d p(u(rng), v(rng));
    Eigen::Vector2d n, back;
    ASSERT_TRUE(camera.undistortion_lut().Undistort(p, n)) << p.transpose();
    worst_exact = std::max(worst_exact, (model.Distort(n) - p).norm());
    ASSERT_TRUE(camera.distortion_lut().Distort(n, back));
    worst_both = std::max(worst_both, (back - p).norm());
  }
  EXPECT_LE(worst_exact, 0.01);
  EXPECT_LE(worst_both, 0.01);
}

TEST(UndistortionLutTest, DistortionTableMatchesTheExactModel) {
  const Camera camera(DefaultWideAngleCamera());
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> uni(-1.0, 1.0);
  int inside = 0;
  for (int i = 0; i < 100000; ++i) {
    const Eigen::Vector2d n(3.2 * uni(rng), 2.5 * uni(rng));
    Eigen::Vector2d p;
    if (!camera.distortion_lut().Distort(n, p)) continue;
    ++inside;
    EXPECT_LE((p - camera.model().Distort(n)).norm(), 0.01) << n.transpose();
  }
  EXPECT_GT(inside, 50000);
}

TEST(UndistortionLutTest, ValidityMaskFollowsTheInvertibleRegion) {
  CameraParameters p;
  p.image_size = {320, 240};
  p.fx = p.fy = 125.0;
  p.cx = 160.0;
  p.cy = 120.0;
  p.distortion = {-0.12, 0.0, 0.0, 0.0, 0.0};  // folds back before the corners
  const CameraModel model(p);
  const Camera camera(model);
  const cv::Mat mask = camera.undistortion_lut().ValidMask();
  int valid = 0, invalid = 0;
  for (int v = 0; v < p.image_size.height; ++v)
    for (int u = 0; u < p.image_size.width; ++u) {
      const bool exact_ok = model.Undistort({u, v}).ok();
      EXPECT_EQ(mask.at<uint8_t>(v, u) != 0, exact_ok) << u << "," << v;
      (exact_ok ? valid : invalid)++;
      Eigen::Vector2d n;
      if (!exact_ok) {
        EXPECT_FALSE(camera.undistortion_lut().Undistort({u, v}, n));
      }
    }
  EXPECT_GT(valid, 0);
  EXPECT_GT(invalid, 0);
  // Beyond the invertible radius the Camera answers nothing rather than a folded guess.
  EXPECT_FALSE(camera.PixelToNormalized({0.0, 0.0}).has_value());
  EXPECT_FALSE(camera.NormalizedToPixel({2.0, 0.0}).has_value());
}

TEST(UndistortionLutTest, BadOptionsAreNamed) {
  DistortionLut::Options o;
  std::string why;
  o.cell_px = 0.0;
  EXPECT_FALSE(o.Check(&why));
  EXPECT_NE(why.find("cell_px"), std::string::npos);
  o.cell_px = 1.0;
  o.margin_cells = -1;
  EXPECT_FALSE(o.Check(&why));
  EXPECT_NE(why.find("margin_cells"), std::string::npos);
}

}  // namespace
}  // namespace sv::vision
