#include "vision/camera/undistortion_lut.h"

#include <chrono>
#include <cmath>
#include <cstdio>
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

namespace sv::vision {
namespace {

// A fisheye lens whose image circle lies inside the frame: its pixels reach 89 deg off the axis,
// 50 normalized units out, where an unbounded distortion table took 930 MB. The table stops at
// max_off_axis_deg; beyond it the exact model answers.
TEST(UndistortionLutTest, TheDistortionTableIsBoundedToWhatTheImageSees) {
  const CameraModel fisheye = ExampleFisheyeCamera();
  double best_ms = 1e9;
  size_t bytes = 0;
  for (int i = 0; i < 3; ++i) {  // the quickest of three: a busy machine slows single runs
    const auto t0 = std::chrono::steady_clock::now();
    const Camera camera(fisheye);
    best_ms = std::min(best_ms, std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
    bytes = camera.table_bytes();
  }
  const Camera camera(fisheye);
  const DistortionLut& table = camera.distortion_lut();
  std::printf("[tables] fisheye 960x600: built in %.0f ms, %.1f MiB (distortion %dx%d nodes, rays to %.1f deg, kept to %.0f deg)\n",
              best_ms, bytes / 1048576.0, table.columns(), table.rows(), table.image_off_axis_deg(), table.max_off_axis_deg());
  EXPECT_LE(bytes, size_t{64} << 20);
  EXPECT_LE(best_ms, 500.0);
  EXPECT_TRUE(table.clipped());
  EXPECT_GT(table.image_off_axis_deg(), 88.0);
  const double bound = std::tan(80.0 * M_PI / 180.0);
  EXPECT_LE(std::max(std::abs(table.a0()), std::abs(table.a1())), bound + 0.1);
  // Inside the bound the table is the model; beyond it the table declines and the camera is exact.
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> angle(0.0, 2 * M_PI), off_axis(0.0, 88.0 * M_PI / 180.0);
  int inside = 0, beyond = 0;
  for (int i = 0; i < 20000; ++i) {
    const double phi = angle(rng), theta = off_axis(rng);
    const Eigen::Vector2d n = std::tan(theta) * Eigen::Vector2d(std::cos(phi), std::sin(phi));
    const Eigen::Vector2d exact = fisheye.Distort(n);
    if (!fisheye.InImage(exact)) continue;
    Eigen::Vector2d p;
    if (theta < 79.0 * M_PI / 180.0) {
      ASSERT_TRUE(table.Distort(n, p)) << theta * 180 / M_PI << " deg";
      EXPECT_LE((p - exact).norm(), 0.01) << theta * 180 / M_PI << " deg";
      ++inside;
    } else if (theta > 81.0 * M_PI / 180.0) {
      EXPECT_FALSE(table.Distort(n, p)) << theta * 180 / M_PI << " deg";
      const auto q = camera.NormalizedToPixel(n);
      ASSERT_TRUE(q.has_value());
      EXPECT_LE((*q - exact).norm(), 1e-9);
      ++beyond;
    }
  }
  EXPECT_GT(inside, 1000);
  EXPECT_GT(beyond, 100);
  // The undistortion table answers inside the image circle (on its rim, where a neighbouring node
  // is outside it, it declines and the camera's Newton answers), and never outside it.
  int rim = 0;
  for (int v = 0; v < fisheye.height(); v += 3)
    for (int u = 0; u < fisheye.width(); u += 3) {
      Eigen::Vector2d n;
      const UndistortResult exact = fisheye.Undistort({u, v});
      const bool table_ok = camera.undistortion_lut().Undistort({u, v}, n);
      EXPECT_TRUE(!table_ok || exact.ok()) << u << "," << v;
      EXPECT_EQ(camera.PixelToNormalized({u, v}).has_value(), exact.ok()) << u << "," << v;
      if (exact.ok() && !table_ok) {
        ++rim;
        EXPECT_FALSE(fisheye.Undistort({u + 1.0, v + 1.0}).ok() && fisheye.Undistort({u + 1.0, v + 0.0}).ok() &&
                     fisheye.Undistort({u + 0.0, v + 1.0}).ok())
            << u << "," << v << ": the table declined inside the image circle";
      }
    }
  EXPECT_LT(rim, 200);
}

TEST(UndistortionLutTest, AByteBudgetCoarsensTheDistortionTableInsteadOfGrowingIt) {
  DistortionLut::Options small;
  small.max_bytes = size_t{1} << 20;
  const Camera camera(DefaultWideAngleCamera(), small);
  const DistortionLut& table = camera.distortion_lut();
  EXPECT_LE(table.bytes(), small.max_bytes);
  EXPECT_GT(table.cell_px(), small.cell_px);
  EXPECT_FALSE(table.clipped());  // the default lens's rays (75.5 deg) are all inside 80 deg
  // Coarser, still the model to a few hundredths of a pixel over the image.
  double worst = 0.0;
  for (int v = 0; v < camera.height(); v += 7)
    for (int u = 0; u < camera.width(); u += 7) {
      Eigen::Vector2d n, p;
      ASSERT_TRUE(camera.undistortion_lut().Undistort({u, v}, n));
      ASSERT_TRUE(table.Distort(n, p));
      worst = std::max(worst, (p - Eigen::Vector2d(u, v)).norm());
    }
  EXPECT_LT(worst, 0.05);
  DistortionLut::Options bad;
  bad.max_off_axis_deg = 90.0;
  std::string why;
  EXPECT_FALSE(bad.Check(&why));
  EXPECT_NE(why.find("max_off_axis_deg"), std::string::npos);
  // A table of nothing answers nothing.
  const UndistortionLut empty;
  Eigen::Vector2d n;
  EXPECT_FALSE(empty.Undistort({-0.5, -0.5}, n));
}

}  // namespace
}  // namespace sv::vision
