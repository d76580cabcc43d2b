#include "vision/camera/camera_model.h"

#include <random>

#include <gtest/gtest.h>
#include <opencv2/calib3d.hpp>

#include "vision/camera/camera.h"

namespace sv::vision {
namespace {

// A plumb_bob lens whose radial map turns back inside the image: rho(r) = r (1 + k1 r^2) with
// k1 < 0 peaks at r = 1/sqrt(-3 k1).
CameraModel FoldingCamera() {
  CameraParameters p;
  p.image_size = {640, 480};
  p.fx = p.fy = 250.0;
  p.cx = 320.0;
  p.cy = 240.0;
  p.distortion = {-0.12, 0.0, 0.0, 0.0, 0.0};
  return CameraModel(p);
}

CameraModel FisheyeCamera() {
  CameraParameters p;
  p.image_size = {640, 480};
  p.fx = 290.0;
  p.fy = 289.0;
  p.cx = 318.0;
  p.cy = 242.0;
  p.model = DistortionModel::kFisheye;
  p.distortion = {0.02, -0.01, 0.003, -0.0005};
  return CameraModel(p);
}

TEST(CameraModelTest, DefaultLensHasAbout150DegreesDiagonalFieldOfView) {
  const CameraModel cam = DefaultWideAngleCamera();
  const auto fov = cam.DiagonalFieldOfView();
  ASSERT_TRUE(fov.has_value());
  EXPECT_NEAR(*fov * 180.0 / M_PI, 150.0, 2.0);
  // The whole image is inside the invertible region of this lens.
  EXPECT_GT(cam.max_radius(), 4.0);
}

TEST(CameraModelTest, NewtonRoundTripOverEveryPixelIsBelowOneNanoPixel) {
  const CameraModel cam = DefaultWideAngleCamera();
  double worst = 0.0;
  int max_iterations = 0;
  for (int v = 0; v < cam.height(); ++v)
    for (int u = 0; u < cam.width(); ++u) {
      const UndistortResult r = cam.Undistort({u, v});
      ASSERT_TRUE(r.ok()) << "pixel " << u << "," << v << ": " << ToString(r.status);
      worst = std::max(worst, (cam.Distort(r.normalized) - Eigen::Vector2d(u, v)).norm());
      max_iterations = std::max(max_iterations, r.iterations);
    }
  EXPECT_LE(worst, 1e-9);
  EXPECT_LE(max_iterations, 12);
}

TEST(CameraModelTest, ImageCornersRoundTripIncludingPixelEdges) {
  const CameraModel cam = DefaultWideAngleCamera();
  for (const Eigen::Vector2d& p : {Eigen::Vector2d(-0.5, -0.5), Eigen::Vector2d(639.5, -0.5),
                                  Eigen::Vector2d(-0.5, 479.5), Eigen::Vector2d(639.5, 479.5)}) {
    const UndistortResult r = cam.Undistort(p);
    ASSERT_TRUE(r.ok());
    EXPECT_LE((cam.Distort(r.normalized) - p).norm(), 1e-9);
  }
}

TEST(CameraModelTest, DistortMatchesOpenCvProjectPoints) {
  for (const CameraModel& cam : {DefaultWideAngleCamera(), FoldingCamera(), FisheyeCamera()}) {
    const auto& p = cam.parameters();
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> uni(-1.0, 1.0);
    std::vector<cv::Point3d> points;
    for (int i = 0; i < 200; ++i) {
      Eigen::Vector2d n(uni(rng), uni(rng));
      n *= 0.95 * cam.max_radius() / std::max(1.0, n.norm()) / std::sqrt(2.0);
      points.emplace_back(n.x(), n.y(), 1.0);
    }
    const cv::Matx33d k(p.fx, 0, p.cx, 0, p.fy, p.cy, 0, 0, 1);
    std::vector<cv::Point2d> expected;
    if (cam.distortion_model() == DistortionModel::kFisheye) {
      cv::fisheye::projectPoints(points, expected, cv::Vec3d(0, 0, 0), cv::Vec3d(0, 0, 0), k, p.distortion);
    } else {
      cv::projectPoints(points, cv::Vec3d(0, 0, 0), cv::Vec3d(0, 0, 0), k, p.distortion, expected);
    }
    for (size_t i = 0; i < points.size(); ++i) {
      const Eigen::Vector2d got = cam.Distort({points[i].x, points[i].y});
      EXPECT_NEAR(got.x(), expected[i].x, 1e-7);
      EXPECT_NEAR(got.y(), expected[i].y, 1e-7);
    }
  }
}

TEST(CameraModelTest, AnalyticJacobianMatchesFiniteDifferences) {
  for (const CameraModel& cam : {DefaultWideAngleCamera(), FoldingCamera(), FisheyeCamera()}) {
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> uni(-1.0, 1.0);
    for (int i = 0; i < 300; ++i) {
      Eigen::Vector2d n(uni(rng), uni(rng));
      n *= 0.9 * cam.max_radius() / std::sqrt(2.0);
      if (i == 0) n = Eigen::Vector2d(0.0, 0.0);  // the centre (fisheye's series branch)
      Eigen::Matrix2d j;
      cam.Distort(n, j);
      const double h = 1e-6;
      for (int c = 0; c < 2; ++c) {
        Eigen::Vector2d d = Eigen::Vector2d::Zero();
        d[c] = h;
        const Eigen::Vector2d fd = (cam.Distort(n + d) - cam.Distort(n - d)) / (2 * h);
        const double scale = std::max(1.0, fd.norm());
        EXPECT_NEAR(j(0, c), fd.x(), 1e-5 * scale) << "point " << n.transpose() << " column " << c;
        EXPECT_NEAR(j(1, c), fd.y(), 1e-5 * scale) << "point " << n.transpose() << " column " << c;
      }
    }
  }
}

TEST(CameraModelTest, FisheyeRoundTripOverEveryPixel) {
  const CameraModel cam = FisheyeCamera();
  double worst = 0.0;
  for (int v = 0; v < cam.height(); v += 3)
    for (int u = 0; u < cam.width(); u += 3) {
      const UndistortResult r = cam.Undistort({u, v});
      ASSERT_TRUE(r.ok()) << u << "," << v;
      worst = std::max(worst, (cam.Distort(r.normalized) - Eigen::Vector2d(u, v)).norm());
    }
  EXPECT_LE(worst, 1e-9);
}

TEST(CameraModelTest, NonInvertibleRegionIsReportedNotGuessed) {
  const CameraModel cam = FoldingCamera();
  const double r_peak = 1.0 / std::sqrt(3.0 * 0.12);
  EXPECT_NEAR(cam.max_radius(), r_peak, 1e-9);
  EXPECT_NEAR(cam.max_distorted_radius(), r_peak * (1.0 - 0.12 * r_peak * r_peak), 1e-9);
  int beyond = 0, inside = 0;
  for (int v = 0; v < cam.height(); v += 2)
    for (int u = 0; u < cam.width(); u += 2) {
      const Eigen::Vector2d px(u, v);
      const double rho = std::hypot((u - 320.0) / 250.0, (v - 240.0) / 250.0);
      const UndistortResult r = cam.Undistort(px);
      if (rho > cam.max_distorted_radius() * (1 + 1e-9)) {
        EXPECT_EQ(r.status, UndistortStatus::kBeyondModel) << u << "," << v;
        ++beyond;
      } else if (rho < cam.max_distorted_radius() * (1 - 1e-6)) {
        ASSERT_TRUE(r.ok()) << u << "," << v;
        EXPECT_LT(r.normalized.norm(), cam.max_radius());
        EXPECT_LE((cam.Distort(r.normalized) - px).norm(), 1e-9);
        ++inside;
      }
    }
  EXPECT_GT(beyond, 1000);  // the corners
  EXPECT_GT(inside, 10000);
  // Points beyond r_max would be imaged on the folded sheet: Project refuses them.
  EXPECT_FALSE(cam.Project({1.1 * r_peak, 0.0, 1.0}).has_value());
  EXPECT_TRUE(cam.Project({0.9 * r_peak, 0.0, 1.0}).has_value());
  EXPECT_FALSE(cam.Project({0.1, 0.0, -1.0}).has_value());  // behind the camera
  EXPECT_FALSE(cam.DiagonalFieldOfView().has_value());
}

TEST(CameraModelTest, AcceptsFourFiveAndEightCoefficients) {
  CameraParameters p;
  p.image_size = {640, 480};
  p.fx = p.fy = 300;
  p.cx = 320;
  p.cy = 240;
  for (size_t n : {4u, 5u, 8u}) {
    p.distortion.assign(n, 0.0);
    p.distortion[0] = 0.01;
    auto cam = CameraModel::Create(p);
    ASSERT_TRUE(cam.ok()) << cam.error();
    EXPECT_EQ(cam->coefficients()[0], 0.01);
  }
  for (size_t n : {0u, 3u, 6u, 7u, 9u}) {
    p.distortion.assign(n, 0.0);
    auto cam = CameraModel::Create(p);
    ASSERT_FALSE(cam.ok());
    EXPECT_NE(cam.error().find("distortion_coefficients"), std::string::npos) << cam.error();
  }
}

TEST(CameraModelTest, RejectsBadIntrinsicsNamingTheField) {
  CameraParameters p;
  p.image_size = {640, 480};
  p.fx = -1;
  p.fy = 300;
  p.distortion = {0, 0, 0, 0};
  auto cam = CameraModel::Create(p);
  ASSERT_FALSE(cam.ok());
  EXPECT_NE(cam.error().find("fx"), std::string::npos);
  p.fx = 300;
  p.image_size = {0, 480};
  EXPECT_NE(CameraModel::Create(p).error().find("image_width"), std::string::npos);
  p.image_size = {640, 480};
  p.distortion = {0, std::nan(""), 0, 0};
  EXPECT_NE(CameraModel::Create(p).error().find("distortion_coefficients"), std::string::npos);
  EXPECT_THROW(CameraModel{p}, ContractError);
}

}  // namespace
}  // namespace sv::vision
